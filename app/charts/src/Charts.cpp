#include "pathlab/charts/Charts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSet>
#include <QtCharts/QBoxPlotSeries>
#include <QtCharts/QBoxSet>
#include <QtCharts/QChart>
#include <QtCharts/QCategoryAxis>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QStackedBarSeries>
#include <QtCharts/QValueAxis>
#include <QtCore/QRegularExpression>
#include <QtGui/QFontMetricsF>
#include <QtGui/QPen>

#include "pathlab/charts/Export.h"

namespace pathlab::charts
{

namespace
{

constexpr int kDefaultWidthPx = 900;    // label angles until the real size is known (renderChart refits)
constexpr double kBoxFillAlpha = 0.45;  // fill light enough that the median line stays visible

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

QString axisTitle(const std::string &valueLabel, const std::string &title, const std::string &unit)
{
    QString t = qs(valueLabel.empty() ? title : valueLabel);
    if (!unit.empty())
        t += QStringLiteral(" (%1)").arg(qs(unit));
    return t;
}

/// Colours for @p labels: explicit ones win, the rest come from plannerColors() over all labels.
template <typename Item>
std::vector<QColor> resolveColors(const std::vector<Item> &items)
{
    std::vector<std::string> labels;
    labels.reserve(items.size());
    for (const auto &item : items)
        labels.push_back(item.label);
    const std::vector<Rgba> defaults = plannerColors(labels);
    std::vector<QColor> colors;
    colors.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i)
        colors.push_back(toQColor(items[i].color.value_or(defaults[i])));
    return colors;
}

/// QBarCategoryAxis silently drops repeated categories, which would shift every later box one slot left.
template <typename Item>
QStringList uniqueNames(const std::vector<Item> &items)
{
    QStringList out;
    std::set<QString> seen;
    for (const auto &item : items)
    {
        const QString name = qs(item.label);
        QString l = name;
        for (int k = 2; seen.count(l) != 0; ++k)
            l = QStringLiteral("%1 (%2)").arg(name).arg(k);
        seen.insert(l);
        out.push_back(l);
    }
    return out;
}

/// A category label: the name, and below it a detail line, centred. Qt Charts lays axis labels out as rich
/// text, where "\n" would be a space.
QString categoryLabel(const QString &name, const QString &detail)
{
    if (detail.isEmpty())
        return name.toHtmlEscaped();
    return QStringLiteral("<center>%1<br>%2</center>").arg(name.toHtmlEscaped(), detail.toHtmlEscaped());
}

/// The lines of a categoryLabel() as plain text, for measuring.
QStringList plainLines(const QString &label)
{
    QString text = label;
    text.replace(QStringLiteral("<br>"), QStringLiteral("\n"));
    text.remove(QRegularExpression(QStringLiteral("<[^>]*>")));
    text.replace(QStringLiteral("&lt;"), QStringLiteral("<"))
        .replace(QStringLiteral("&gt;"), QStringLiteral(">"))
        .replace(QStringLiteral("&quot;"), QStringLiteral("\""))
        .replace(QStringLiteral("&amp;"), QStringLiteral("&"));
    return text.split(QLatin1Char('\n'));
}

void styleChart(QChart *chart, const std::string &title)
{
    chart->setTitle(qs(title));
    QFont titleFont = chart->titleFont();
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.35);
    titleFont.setBold(true);
    chart->setTitleFont(titleFont);
    chart->legend()->hide();  // the x axis names every box; a legend would repeat it
    chart->setBackgroundRoundness(0);
    chart->setBackgroundBrush(Qt::white);
    chart->setAnimationOptions(QChart::NoAnimation);  // offscreen renders must show the final state
    chart->setMargins(QMargins(8, 4, 16, 8));
}

void styleAxisTitle(QAbstractAxis *axis, const QString &title)
{
    axis->setTitleText(title);
    QFont f = axis->titleFont();
    f.setBold(true);
    axis->setTitleFont(f);
}

QBarCategoryAxis *makeCategoryAxis(const QStringList &categories)
{
    auto *axis = new QBarCategoryAxis;
    axis->append(categories);
    axis->setGridLineVisible(false);
    axis->setTruncateLabels(false);  // "InformedRRTst..." says nothing; turned labels have room for full names
    return axis;
}

/// printf-style label format with as many decimals as the tick step needs.
QString linearLabelFormat(double min, double max, int tickCount)
{
    const double step = (max - min) / std::max(1, tickCount - 1);
    int decimals = 0;
    if (step > 0.0 && std::isfinite(step))
        decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 8);
    return QStringLiteral("%.%1f").arg(decimals);
}

/// Tick values 1-2-5 per decade (or whole decades when those are too many) between @p lo and @p hi > 0.
std::vector<double> logTicks(double lo, double hi)
{
    const int firstDecade = static_cast<int>(std::floor(std::log10(lo))) - 1;
    const int lastDecade = static_cast<int>(std::ceil(std::log10(hi))) + 1;
    const auto collect = [&](std::initializer_list<double> mantissas, int decadeStep)
    {
        std::vector<double> ticks;
        for (int d = firstDecade; d <= lastDecade; d += decadeStep)
            for (const double m : mantissas)
            {
                // Round so that labels read 0.002, not 0.0020000000000000000416.
                const double v = std::stod(QString::number(m * std::pow(10.0, d), 'g', 6).toStdString());
                if (v >= lo && v <= hi)
                    ticks.push_back(v);
            }
        return ticks;
    };
    std::vector<double> ticks = collect({1.0, 2.0, 5.0}, 1);
    if (ticks.size() > 10)
        ticks = collect({1.0}, 1);
    if (ticks.size() > 10)
        ticks = collect({1.0}, 2);
    if (ticks.size() < 3)
        ticks = collect({1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0}, 1);
    return ticks;
}

/// The y axis and how a value maps onto it (identity, or log10 for a log scale).
struct ValueAxis
{
    QAbstractAxis *axis = nullptr;
    bool log = false;
    double min = 0.0;  ///< axis bottom, in axis coordinates

    double map(double v) const
    {
        return log ? std::log10(v) : v;
    }
};

ValueAxis makeValueAxis(double lo, double hi, bool logScale, bool fromZero)
{
    if (logScale)
    {
        // QLogValueAxis labels powers of ten only, so a box spanning 0.004-0.006 s would sit between
        // unlabelled grid lines. Instead the values go in as log10(v) on a linear axis whose ticks are
        // labelled in the original unit at 1-2-5 steps: the same picture, readable.
        if (!(lo > 0.0 && hi >= lo))
        {
            lo = 1.0;
            hi = 10.0;
        }
        const double aMin = lo / 1.4;
        const double aMax = hi * 1.4;
        auto *axis = new QCategoryAxis;
        axis->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
        axis->setRange(std::log10(aMin), std::log10(aMax));
        axis->setStartValue(std::log10(aMin));
        for (const double t : logTicks(aMin, aMax))
            axis->append(QString::number(t, 'g', 6), std::log10(t));
        return {axis, true, std::log10(aMin)};
    }
    auto *axis = new QValueAxis;
    if (!(hi >= lo))
    {  // no data at all
        lo = 0.0;
        hi = 1.0;
    }
    double span = hi - lo;
    if (span <= 0.0)
    {  // one value, or all equal: give the box some room
        span = std::max(std::abs(hi) * 0.2, 1.0);
        lo -= span / 2.0;
        hi += span / 2.0;
    }
    double aMin = lo - 0.06 * span;
    const double aMax = hi + 0.06 * span;
    if (fromZero || (lo >= 0.0 && aMin < 0.0))
        aMin = 0.0;  // non-negative metrics never get a negative axis
    axis->setRange(aMin, aMax);
    axis->setTickCount(6);
    axis->applyNiceNumbers();
    axis->setLabelFormat(linearLabelFormat(axis->min(), axis->max(), axis->tickCount()));
    return {axis, false, axis->min()};
}

}  // namespace

void fitCategoryLabels(QChart *chart, int widthPx)
{
    if (chart == nullptr)
        return;
    for (QAbstractAxis *a : chart->axes(Qt::Horizontal))
    {
        auto *axis = qobject_cast<QBarCategoryAxis *>(a);
        if (axis == nullptr || axis->count() == 0)
            continue;
        const QFontMetricsF fm(axis->labelsFont());
        double widest = 0.0;
        for (const QString &c : axis->categories())
            for (const QString &line : plainLines(c))
                widest = std::max(widest, fm.horizontalAdvance(line));
        // The plot area is most of the chart; the y axis and margins take the rest.
        const double slot = (static_cast<double>(widthPx) - 120.0) / static_cast<double>(axis->count());
        const auto lines = static_cast<double>(plainLines(axis->categories().front()).size());
        if (widest + 12.0 <= slot)
            axis->setLabelsAngle(0);
        else if (fm.height() * lines * 1.6 <= slot)
            axis->setLabelsAngle(-45);
        else
            axis->setLabelsAngle(-90);
    }
}

QColor toQColor(const Rgba &color)
{
    return QColor::fromRgbF(color.r, color.g, color.b, color.a);
}

BoxStats boxStatsFor(const BoxPlotSpec &spec, const MetricSamples &samples)
{
    if (!spec.logScale)
        return computeBoxStats(samples.values, spec.whiskers);
    std::vector<double> positive;
    positive.reserve(samples.values.size());
    std::copy_if(samples.values.begin(), samples.values.end(), std::back_inserter(positive),
                 [](double v) { return v > 0.0; });
    return computeBoxStats(std::move(positive), spec.whiskers);
}

QChart *makeBoxPlotChart(const BoxPlotSpec &spec)
{
    ensureApplication();
    const std::vector<QColor> colors = resolveColors(spec.series);

    std::vector<BoxStats> stats;
    stats.reserve(spec.series.size());
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    const QStringList names = uniqueNames(spec.series);
    QStringList labels;
    for (const auto &s : spec.series)
    {
        stats.push_back(boxStatsFor(spec, s));
        const BoxStats &b = stats.back();
        if (!b.empty())
        {
            lo = std::min(lo, b.min);
            hi = std::max(hi, b.max);
        }
        QString detail;
        if (spec.showCounts)
            detail = b.empty() ? QStringLiteral("no data") : QStringLiteral("n = %1").arg(b.count);
        labels.push_back(categoryLabel(names[labels.size()], detail));
    }

    auto *chart = new QChart;
    styleChart(chart, spec.title);
    const ValueAxis y = makeValueAxis(lo, hi, spec.logScale, false);
    QAbstractAxis *yAxis = y.axis;
    QString yTitle = axisTitle(spec.valueLabel, spec.title, spec.unit);
    if (spec.logScale)
        yTitle += QStringLiteral(", log scale");
    styleAxisTitle(yAxis, yTitle);
    QBarCategoryAxis *xAxis = makeCategoryAxis(labels);
    const double floorValue = y.min;

    auto *boxes = new QBoxPlotSeries;
    boxes->setName(qs(spec.title));
    boxes->setBoxWidth(0.55);
    std::vector<QScatterSeries *> outlierSeries;
    for (std::size_t i = 0; i < stats.size(); ++i)
    {
        const BoxStats &b = stats[i];
        QBoxSet *set = nullptr;
        if (b.empty())
        {
            // A placeholder keeps later boxes in their categories; drawn with no pen and no brush.
            set = new QBoxSet(floorValue, floorValue, floorValue, floorValue, floorValue, labels[i]);
            // Transparent rather than Qt::NoPen: the box plot item draws its whiskers with the theme pen
            // when a set has no pen.
            set->setPen(QPen(Qt::transparent));
            set->setBrush(Qt::NoBrush);
        }
        else
        {
            set = new QBoxSet(y.map(b.lowerExtreme), y.map(b.lowerQuartile), y.map(b.median), y.map(b.upperQuartile),
                              y.map(b.upperExtreme), labels[i]);
            QColor fill = colors[i];
            fill.setAlphaF(static_cast<float>(kBoxFillAlpha * fill.alphaF()));
            QPen pen(colors[i].darker(130));
            pen.setWidthF(1.8);
            set->setPen(pen);
            set->setBrush(fill);
        }
        boxes->append(set);
        // A single run gives a flat box, easy to miss: mark it with a dot as well.
        std::vector<double> dotValues = b.outliers;
        if (b.count == 1)
            dotValues.push_back(b.median);
        if (!dotValues.empty())
        {
            auto *dots = new QScatterSeries;
            dots->setName(labels[i] + (b.count == 1 ? QStringLiteral(" value") : QStringLiteral(" outliers")));
            dots->setMarkerShape(QScatterSeries::MarkerShapeCircle);
            dots->setMarkerSize(7.0);
            QColor fill = colors[i];
            fill.setAlphaF(0.35F);
            dots->setColor(fill);
            dots->setBorderColor(colors[i].darker(130));
            for (const double v : dotValues)
                dots->append(static_cast<double>(i), y.map(v));
            outlierSeries.push_back(dots);
        }
    }

    chart->addSeries(boxes);
    for (auto *dots : outlierSeries)
        chart->addSeries(dots);
    chart->addAxis(xAxis, Qt::AlignBottom);
    chart->addAxis(yAxis, Qt::AlignLeft);
    fitCategoryLabels(chart, kDefaultWidthPx);
    boxes->attachAxis(xAxis);
    boxes->attachAxis(yAxis);
    for (auto *dots : outlierSeries)
    {
        // The category axis spans -0.5 .. n-0.5, so category i sits at x = i for an xy series too.
        dots->attachAxis(xAxis);
        dots->attachAxis(yAxis);
    }
    return chart;
}

QChart *makeBarChart(const BarChartSpec &spec)
{
    ensureApplication();
    const std::vector<QColor> colors = resolveColors(spec.bars);
    const auto n = static_cast<qsizetype>(spec.bars.size());

    const QStringList names = uniqueNames(spec.bars);
    QStringList labels;
    double hi = 0.0;
    double lo = 0.0;
    for (const auto &bar : spec.bars)
    {
        QString detail;
        if (!std::isfinite(bar.value))
        {
            detail = QStringLiteral("no data");
        }
        else
        {
            hi = std::max(hi, bar.value);
            lo = std::min(lo, bar.value);
            if (!spec.valueFormat.empty())
                detail = QString::asprintf(spec.valueFormat.c_str(), bar.value) +
                         (spec.unit.empty() ? QString() : QStringLiteral(" ") + qs(spec.unit));
        }
        labels.push_back(categoryLabel(names[labels.size()], detail));
    }

    auto *chart = new QChart;
    styleChart(chart, spec.title);
    auto *series = new QStackedBarSeries;
    series->setBarWidth(0.6);
    for (qsizetype i = 0; i < n; ++i)
    {
        const auto &bar = spec.bars[static_cast<std::size_t>(i)];
        // One set per bar, zero outside its own category: stacked, that gives centred bars in their own colours.
        auto *set = new QBarSet(labels[i]);
        for (qsizetype k = 0; k < n; ++k)
            set->append(k == i && std::isfinite(bar.value) ? bar.value : 0.0);
        set->setColor(colors[static_cast<std::size_t>(i)]);
        set->setBorderColor(colors[static_cast<std::size_t>(i)].darker(130));
        series->append(set);
    }
    chart->addSeries(series);

    QBarCategoryAxis *xAxis = makeCategoryAxis(labels);
    QAbstractAxis *yAxis = nullptr;
    if (spec.maxValue)
    {
        auto *axis = new QValueAxis;
        axis->setRange(std::min(0.0, lo), *spec.maxValue);
        axis->setTickCount(6);
        axis->setLabelFormat(linearLabelFormat(axis->min(), axis->max(), axis->tickCount()));
        yAxis = axis;
    }
    else
    {
        yAxis = makeValueAxis(lo, hi, false, true).axis;
    }
    styleAxisTitle(yAxis, axisTitle(spec.valueLabel, spec.title, spec.unit));
    chart->addAxis(xAxis, Qt::AlignBottom);
    chart->addAxis(yAxis, Qt::AlignLeft);
    series->attachAxis(xAxis);
    series->attachAxis(yAxis);
    fitCategoryLabels(chart, kDefaultWidthPx);
    return chart;
}

}  // namespace pathlab::charts
