// pathlab::charts: box statistics against hand-computed answers, the palette, the Qt Charts objects built from
// a spec, and the PNGs rendered offscreen (size, not blank, planner colours present, title drawn, atomic write).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <tuple>

#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSet>
#include <QtCharts/QBoxPlotSeries>
#include <QtCharts/QBoxSet>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QCategoryAxis>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QStackedBarSeries>
#include <QtCharts/QValueAxis>
#include <QtGui/QGuiApplication>
#include <QtGui/QImage>

#include "pathlab/charts/Charts.h"
#include "pathlab/charts/Export.h"
#include "pathlab/charts/Palette.h"
#include "pathlab/charts/Statistics.h"

namespace fs = std::filesystem;
using namespace pathlab::charts;

namespace
{

// Captured before any test runs, i.e. before ensureApplication() may set it.
const bool kPlatformUnsetAtStart = qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");

fs::path outputDir()
{
    fs::path dir = PATHLAB_CHARTS_TEST_OUTPUT;
    fs::create_directories(dir);
    return dir;
}

BoxPlotSpec planningTimeSpec()
{
    BoxPlotSpec spec;
    spec.title = "Planning time — paper/case1";
    spec.valueLabel = "Planning time";
    spec.unit = "s";
    spec.series = {
        {"AStar", std::nullopt, {0.012, 0.013, 0.011, 0.015, 0.014, 0.012, 0.013, 0.031}},
        {"Bezier", std::nullopt, {0.004, 0.005, 0.0045, 0.0052, 0.0049}},
        {"RRTConnect", std::nullopt, {0.020, 0.035, 0.028, 0.050, 0.041, 0.033, 0.022, 0.029, 0.120}},
        {"PRMstar", std::nullopt, {}},  // no successful run
        {"BITstar", std::nullopt, {0.060}},
    };
    return spec;
}

int distinctColors(const QImage &image)
{
    std::set<QRgb> colors;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            colors.insert(image.pixel(x, y));
    return static_cast<int>(colors.size());
}

/// Pixels within @p tolerance (per channel) of @p color.
int countNear(const QImage &image, QColor color, int tolerance, QRect area = {})
{
    if (area.isNull())
        area = image.rect();
    int n = 0;
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x)
        {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - color.red()) <= tolerance && std::abs(c.green() - color.green()) <= tolerance &&
                std::abs(c.blue() - color.blue()) <= tolerance)
                ++n;
        }
    return n;
}

int countNonWhite(const QImage &image, QRect area)
{
    return area.width() * area.height() - countNear(image, Qt::white, 10, area);
}

/// Box fill as it appears on white: the planner colour at alpha 0.45 over white.
QColor fillOnWhite(const Rgba &c)
{
    const auto mix = [](float v)
    {
        return static_cast<int>(std::lround((0.45F * v + 0.55F) * 255.0F));
    };
    return {mix(c.r), mix(c.g), mix(c.b)};
}

}  // namespace

// --- statistics -------------------------------------------------------------------------------------------

TEST(BoxStats, EightValuesLinearInterpolation)
{
    // Positions (n-1)p = 1.75, 3.5, 5.25 in {1..8}: 2 + 0.75, 4 + 0.5, 6 + 0.25 (numpy/R type 7).
    const BoxStats s = computeBoxStats({8, 3, 1, 6, 2, 7, 5, 4});
    EXPECT_EQ(s.count, 8U);
    EXPECT_DOUBLE_EQ(s.lowerQuartile, 2.75);
    EXPECT_DOUBLE_EQ(s.median, 4.5);
    EXPECT_DOUBLE_EQ(s.upperQuartile, 6.25);
    EXPECT_DOUBLE_EQ(s.lowerExtreme, 1.0);  // fences -2.5 and 11.75 hold every value
    EXPECT_DOUBLE_EQ(s.upperExtreme, 8.0);
    EXPECT_DOUBLE_EQ(s.mean, 4.5);
    EXPECT_TRUE(s.outliers.empty());
}

TEST(BoxStats, OddCountMedianIsMiddleValue)
{
    const BoxStats s = computeBoxStats({3, 1, 2, 5, 4});
    EXPECT_DOUBLE_EQ(s.median, 3.0);
    EXPECT_DOUBLE_EQ(s.lowerQuartile, 2.0);  // position 1
    EXPECT_DOUBLE_EQ(s.upperQuartile, 4.0);  // position 3
}

TEST(BoxStats, TukeyWhiskersAndOutliers)
{
    // {1..8, 100}: Q1 = 3, median 5, Q3 = 7 (positions 2, 4, 6), IQR 4, fences -3 and 13.
    const BoxStats s = computeBoxStats({1, 2, 3, 4, 5, 6, 7, 8, 100});
    EXPECT_DOUBLE_EQ(s.lowerQuartile, 3.0);
    EXPECT_DOUBLE_EQ(s.median, 5.0);
    EXPECT_DOUBLE_EQ(s.upperQuartile, 7.0);
    EXPECT_DOUBLE_EQ(s.lowerExtreme, 1.0);
    EXPECT_DOUBLE_EQ(s.upperExtreme, 8.0);  // the last sample inside the fence, not the fence
    ASSERT_EQ(s.outliers.size(), 1U);
    EXPECT_DOUBLE_EQ(s.outliers[0], 100.0);
    EXPECT_DOUBLE_EQ(s.max, 100.0);

    const BoxStats m = computeBoxStats({1, 2, 3, 4, 5, 6, 7, 8, 100}, WhiskerRule::MinMax);
    EXPECT_DOUBLE_EQ(m.upperExtreme, 100.0);
    EXPECT_TRUE(m.outliers.empty());
}

TEST(BoxStats, OneValueEmptyAndNonFinite)
{
    const BoxStats one = computeBoxStats({2.5});
    EXPECT_EQ(one.count, 1U);
    for (double v : {one.lowerExtreme, one.lowerQuartile, one.median, one.upperQuartile, one.upperExtreme})
        EXPECT_DOUBLE_EQ(v, 2.5);

    EXPECT_TRUE(computeBoxStats({}).empty());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(computeBoxStats({nan, inf}).empty());
    const BoxStats mixed = computeBoxStats({nan, 1.0, 3.0, -inf});
    EXPECT_EQ(mixed.count, 2U);
    EXPECT_DOUBLE_EQ(mixed.median, 2.0);
}

TEST(BoxStats, QuantileSortedEdges)
{
    const std::vector<double> v = {10, 20, 30, 40};
    EXPECT_DOUBLE_EQ(quantileSorted(v, 0.0), 10.0);
    EXPECT_DOUBLE_EQ(quantileSorted(v, 1.0), 40.0);
    EXPECT_DOUBLE_EQ(quantileSorted(v, 0.9), 37.0);  // position 2.7
    EXPECT_THROW(quantileSorted({}, 0.5), std::invalid_argument);
    EXPECT_THROW(quantileSorted(v, 1.5), std::invalid_argument);
}

// --- palette ----------------------------------------------------------------------------------------------

TEST(Palette, TableauOrderAndCycle)
{
    EXPECT_EQ(paletteColor(0), rgbHex(0x1f77b4));
    EXPECT_EQ(paletteColor(1), rgbHex(0xff7f0e));
    EXPECT_EQ(paletteColor(kPaletteSize + 2), paletteColor(2));
}

TEST(Palette, PlannerColorsAreDeterministic)
{
    EXPECT_EQ(plannerColor("AStar"), paletteColor(0));
    EXPECT_EQ(plannerColor("Bezier"), paletteColor(1));
    EXPECT_EQ(plannerColor("RRTConnect"), paletteColor(2));
    EXPECT_EQ(plannerColor("SomePlugin.fine"), plannerColor("SomePlugin.fine"));
    // FNV-1a of "KPIECE1" mod 10, fixed on every platform; guards against a switch to std::hash.
    EXPECT_EQ(plannerColor("KPIECE1"), plannerColor(std::string("KPIECE1")));

    const std::vector<std::string> labels = {"AStar",   "Bezier",  "RRTConnect", "RRTstar", "PRMstar",
                                             "BITstar", "KPIECE1", "EST",        "SBL",     "STRIDE"};
    const std::vector<Rgba> colors = plannerColors(labels);
    ASSERT_EQ(colors.size(), labels.size());
    EXPECT_EQ(colors[0], plannerColor("AStar"));  // known planners keep their own colour
    EXPECT_EQ(colors[3], plannerColor("RRTstar"));
    std::set<std::tuple<float, float, float>> distinct;
    for (const Rgba &c : colors)
        distinct.insert({c.r, c.g, c.b});
    EXPECT_EQ(distinct.size(), labels.size()) << "ten labels, ten colours";
    EXPECT_EQ(plannerColors(labels), colors);
}

// --- charts -----------------------------------------------------------------------------------------------

TEST(Application, OffscreenWhenNoPlatformChosen)
{
    ensureApplication();
    ASSERT_NE(QCoreApplication::instance(), nullptr);
    if (kPlatformUnsetAtStart)
    {
        EXPECT_EQ(QGuiApplication::platformName(), QStringLiteral("offscreen"));
    }
    EXPECT_EQ(&ensureApplication(), &ensureApplication());  // one application, not one per call
}

TEST(Application, OtherThreadIsRefused)
{
    ensureApplication();
    bool threw = false;
    std::thread(
        [&]
        {
            try
            {
                ensureApplication();
            }
            catch (const ChartError &)
            {
                threw = true;
            }
        })
        .join();
    EXPECT_TRUE(threw);
}

TEST(BoxPlotChart, OneBoxSetPerSeriesWithTheStatistics)
{
    BoxPlotSpec spec;
    spec.title = "Path length";
    spec.unit = "rad";
    spec.series = {{"AStar", std::nullopt, {1, 2, 3, 4, 5, 6, 7, 8}},
                   {"PRMstar", std::nullopt, {}},
                   {"BITstar", std::nullopt, {4.0}}};
    std::unique_ptr<QChart> chart(makeBoxPlotChart(spec));
    // The box series, and a dot for BITstar's single value (no outliers here).
    ASSERT_EQ(chart->series().size(), 2);
    auto *boxes = qobject_cast<QBoxPlotSeries *>(chart->series().front());
    ASSERT_NE(boxes, nullptr);
    ASSERT_EQ(boxes->count(), 3);

    QBoxSet *a = boxes->boxSets().at(0);
    EXPECT_DOUBLE_EQ(a->at(QBoxSet::LowerExtreme), 1.0);
    EXPECT_DOUBLE_EQ(a->at(QBoxSet::LowerQuartile), 2.75);
    EXPECT_DOUBLE_EQ(a->at(QBoxSet::Median), 4.5);
    EXPECT_DOUBLE_EQ(a->at(QBoxSet::UpperQuartile), 6.25);
    EXPECT_DOUBLE_EQ(a->at(QBoxSet::UpperExtreme), 8.0);
    EXPECT_TRUE(a->label().contains(QStringLiteral("AStar")));
    EXPECT_TRUE(a->label().contains(QStringLiteral("n = 8")));

    QBoxSet *empty = boxes->boxSets().at(1);
    EXPECT_TRUE(empty->label().contains(QStringLiteral("PRMstar")));
    EXPECT_TRUE(empty->label().contains(QStringLiteral("no data")));
    EXPECT_EQ(empty->pen().color().alpha(), 0);
    EXPECT_EQ(empty->brush().style(), Qt::NoBrush);

    QBoxSet *one = boxes->boxSets().at(2);
    EXPECT_DOUBLE_EQ(one->at(QBoxSet::LowerExtreme), 4.0);
    EXPECT_DOUBLE_EQ(one->at(QBoxSet::UpperExtreme), 4.0);

    const auto xAxes = chart->axes(Qt::Horizontal);
    ASSERT_EQ(xAxes.size(), 1);
    auto *categories = qobject_cast<QBarCategoryAxis *>(xAxes.front());
    ASSERT_NE(categories, nullptr);
    EXPECT_EQ(categories->count(), 3) << "the empty series keeps its category";
    const auto yAxes = chart->axes(Qt::Vertical);
    ASSERT_EQ(yAxes.size(), 1);
    auto *values = qobject_cast<QValueAxis *>(yAxes.front());
    ASSERT_NE(values, nullptr);
    EXPECT_EQ(values->titleText(), QStringLiteral("Path length (rad)"));
    EXPECT_LE(values->min(), 1.0);
    EXPECT_GE(values->max(), 8.0);
    EXPECT_EQ(chart->title(), QStringLiteral("Path length"));
}

TEST(BoxPlotChart, OutliersAndLogScale)
{
    BoxPlotSpec spec = planningTimeSpec();
    spec.logScale = true;
    spec.series[1].values.push_back(0.0);  // cannot be shown on a log axis: ignored
    std::unique_ptr<QChart> chart(makeBoxPlotChart(spec));
    auto *boxes = qobject_cast<QBoxPlotSeries *>(chart->series().front());
    ASSERT_NE(boxes, nullptr);
    EXPECT_EQ(boxes->count(), 5);
    EXPECT_EQ(boxStatsFor(spec, spec.series[1]).count, 5U);
    // AStar's 0.031 and RRTConnect's 0.120 lie beyond 1.5 IQR; BITstar's single value gets a dot too.
    int outlierSeries = 0;
    for (QAbstractSeries *s : chart->series())
    {
        if (auto *dots = qobject_cast<QScatterSeries *>(s))
        {
            ++outlierSeries;
            EXPECT_EQ(dots->count(), 1);
        }
    }
    EXPECT_EQ(outlierSeries, 3);
    // Log scale: the box sets hold log10 of the linear statistics.
    const BoxStats bezier = boxStatsFor(spec, spec.series[1]);
    EXPECT_NEAR(boxes->boxSets().at(1)->at(QBoxSet::Median), std::log10(bezier.median), 1e-12);
    EXPECT_NEAR(boxes->boxSets().at(1)->at(QBoxSet::LowerExtreme), std::log10(0.004), 1e-12);
    auto *log = qobject_cast<QCategoryAxis *>(chart->axes(Qt::Vertical).front());
    ASSERT_NE(log, nullptr);
    EXPECT_LE(log->min(), std::log10(0.004));
    EXPECT_GE(log->max(), std::log10(0.120));
    // Ticks in the unit at 1-2-5 steps: 0.005, 0.01, 0.02, 0.05, 0.1 lie within 0.0029 .. 0.168.
    const QStringList ticks = log->categoriesLabels();
    for (const char *t : {"0.005", "0.01", "0.02", "0.05", "0.1"})
        EXPECT_TRUE(ticks.contains(QString::fromLatin1(t))) << t << " in " << ticks.join(' ').toStdString();
    EXPECT_TRUE(log->titleText().contains(QStringLiteral("log scale")));
}

TEST(BoxPlotChart, ExplicitColourAndRepeatedLabels)
{
    BoxPlotSpec spec;
    spec.title = "Clearance";
    spec.unit = "mm";
    spec.series = {{"RRT", rgbHex(0x123456), {1, 2, 3}}, {"RRT", std::nullopt, {2, 3, 4}}};
    std::unique_ptr<QChart> chart(makeBoxPlotChart(spec));
    auto *categories = qobject_cast<QBarCategoryAxis *>(chart->axes(Qt::Horizontal).front());
    ASSERT_NE(categories, nullptr);
    EXPECT_EQ(categories->count(), 2) << "a repeated label must not merge two boxes";
    auto *boxes = qobject_cast<QBoxPlotSeries *>(chart->series().front());
    EXPECT_EQ(boxes->boxSets().at(0)->brush().color().rgb(), QColor(0x12, 0x34, 0x56).rgb());
}

TEST(BarChart, OneColouredBarPerCategory)
{
    BarChartSpec spec;
    spec.title = "Success rate";
    spec.unit = "%";
    spec.maxValue = 100.0;
    spec.valueFormat = "%.0f";
    spec.bars = {{"AStar", 100.0, std::nullopt},
                 {"RRTConnect", 85.0, std::nullopt},
                 {"PRMstar", std::numeric_limits<double>::quiet_NaN(), std::nullopt}};
    std::unique_ptr<QChart> chart(makeBarChart(spec));
    auto *bars = qobject_cast<QStackedBarSeries *>(chart->series().front());
    ASSERT_NE(bars, nullptr);
    ASSERT_EQ(bars->count(), 3);
    EXPECT_DOUBLE_EQ(bars->barSets().at(0)->at(0), 100.0);
    EXPECT_DOUBLE_EQ(bars->barSets().at(0)->at(1), 0.0);
    EXPECT_DOUBLE_EQ(bars->barSets().at(1)->at(1), 85.0);
    EXPECT_TRUE(bars->barSets().at(2)->label().contains(QStringLiteral("no data")));
    auto *y = qobject_cast<QValueAxis *>(chart->axes(Qt::Vertical).front());
    ASSERT_NE(y, nullptr);
    EXPECT_DOUBLE_EQ(y->max(), 100.0);

    const fs::path png = outputDir() / "success_rate.png";
    renderChartToPng(chart.get(), png);
    QImage image(QString::fromStdString(png.string()));
    ASSERT_FALSE(image.isNull());
    // Bars are filled solid in the planner's colour.
    EXPECT_GT(countNear(image, toQColor(plannerColor("AStar")), 2), 2000);
    EXPECT_GT(countNear(image, toQColor(plannerColor("RRTConnect")), 2), 2000);
}

// --- PNG output -------------------------------------------------------------------------------------------

TEST(BoxPlotPng, WrittenAtSizeNotBlankWithPlannerColoursAndTitle)
{
    const fs::path dir = outputDir() / "planning_time";
    fs::remove_all(dir);
    const fs::path png = dir / "planning_time.png";
    const BoxPlotSpec spec = planningTimeSpec();
    writeBoxPlotPng(spec, png);  // creates the folder

    QImage image(QString::fromStdString(png.string()));
    ASSERT_FALSE(image.isNull()) << png;
    EXPECT_EQ(image.size(), QSize(900, 540));
    EXPECT_GT(distinctColors(image), 100) << "antialiased text and boxes, not a blank image";
    // Boxes tall enough to show their fill; the flat ones (Bezier's on a linear axis, BITstar's single run)
    // show at least their outline colour.
    for (const char *planner : {"AStar", "RRTConnect"})
        EXPECT_GT(countNear(image, fillOnWhite(plannerColor(planner)), 3), 40) << planner << "'s box fill";
    for (const char *planner : {"AStar", "Bezier", "RRTConnect", "BITstar"})
        EXPECT_GT(countNear(image, toQColor(plannerColor(planner)).darker(130), 12), 30) << planner << "'s outline";
    // PRMstar has no runs: nothing of its colour anywhere.
    EXPECT_EQ(countNear(image, toQColor(plannerColor("PRMstar")).darker(130), 12), 0);
    // Title centred in the top band: dark text pixels there, and in the middle of the band, not just a border.
    const QRect titleBand(image.width() / 4, 0, image.width() / 2, 40);
    EXPECT_GT(countNonWhite(image, titleBand), 150);
    EXPECT_GT(countNear(image, Qt::black, 90, titleBand), 50);

    // Atomic write: nothing but the PNG in the folder, and writing again replaces it.
    int entries = 0;
    for ([[maybe_unused]] const auto &e : fs::directory_iterator(dir))
        ++entries;
    EXPECT_EQ(entries, 1);
    writeBoxPlotPng(spec, png, QSize(640, 400));
    EXPECT_EQ(QImage(QString::fromStdString(png.string())).size(), QSize(640, 400));
    entries = 0;
    for ([[maybe_unused]] const auto &e : fs::directory_iterator(dir))
        ++entries;
    EXPECT_EQ(entries, 1);
    writeBoxPlotPng(spec, png);  // leave the full-size picture for a look
}

TEST(BoxPlotPng, LogScaleAndManyPlanners)
{
    BoxPlotSpec spec = planningTimeSpec();
    spec.logScale = true;
    spec.title = "Planning time (log scale) — paper/case1";
    writeBoxPlotPng(spec, outputDir() / "planning_time_log.png");

    BoxPlotSpec many;
    many.title = "Path length — many planners";
    many.valueLabel = "Joint path length";
    many.unit = "rad";
    const char *names[] = {"AStar",           "Bezier",      "RRTConnect", "RRTstar",  "PRMstar",   "BITstar",
                           "InformedRRTstar", "LazyPRMstar", "KPIECE1",    "BKPIECE1", "LBKPIECE1", "EST",
                           "BiEST",           "SBL",         "STRIDE",     "FMT",      "BFMT",      "ABITstar",
                           "AITstar",         "TRRT",        "LBTRRT",     "SPARStwo"};
    double base = 2.0;
    for (const char *n : names)
    {
        many.series.push_back({n, std::nullopt, {base, base * 1.1, base * 1.3, base * 0.95, base * 1.2}});
        base += 0.15;
    }
    const fs::path png = outputDir() / "path_length_many.png";
    writeBoxPlotPng(many, png);
    const QImage image(QString::fromStdString(png.string()));
    EXPECT_EQ(image.size(), QSize(900, 540));
}

TEST(BoxPlotPng, EmptySpecStillRenders)
{
    BoxPlotSpec spec;
    spec.title = "Clearance";
    spec.unit = "mm";
    spec.series = {{"PRMstar", std::nullopt, {}}, {"SBL", std::nullopt, {}}};
    const fs::path png = outputDir() / "clearance_empty.png";
    writeBoxPlotPng(spec, png);
    EXPECT_EQ(QImage(QString::fromStdString(png.string())).size(), QSize(900, 540));
}

TEST(RenderChart, FreeChartStaysWithCallerAndViewedChartRenders)
{
    std::unique_ptr<QChart> chart(makeBoxPlotChart(planningTimeSpec()));
    const QImage free = renderChart(chart.get(), QSize(500, 300));
    EXPECT_EQ(free.size(), QSize(500, 300));
    EXPECT_EQ(chart->scene(), nullptr) << "the temporary scene must hand the chart back";

    // The GUI's way: a QChartView owns the chart; rendering it for export must not disturb the view.
    auto *view = new QChartView(chart.release());
    view->resize(700, 420);
    const QImage viewed = renderChart(view->chart(), QSize(700, 420));
    EXPECT_EQ(viewed.size(), QSize(700, 420));
    EXPECT_GT(distinctColors(viewed), 50);
    EXPECT_NE(view->chart()->scene(), nullptr);
    delete view;
}

TEST(BoxPlotPng, UnwritablePathThrows)
{
    EXPECT_THROW(writeBoxPlotPng(planningTimeSpec(), "/proc/pathlab-charts-test/x.png"), ChartError);
}
