#pragma once
/// @file
/// PathLab's charts: box plots of a metric per planner and bar charts (e.g. success rate), built from plain
/// data, as Qt Charts objects the desktop app puts in a QChartView and the CLI renders offscreen
/// (Export.h). One code path for both, so a report's PNG looks like the app's plot.
///
/// The API takes plain data (labels, colours, numbers), not core types: the caller (CLI, GUI) picks the
/// metric out of its results, so this module needs no pathlab::core and core stays free of Qt.
///
/// All functions here need a QApplication; they create an offscreen one if there is none (ensureApplication()
/// in Export.h) and must be called on its thread.

#include <optional>
#include <string>
#include <vector>

#include <QtCore/qglobal.h>
#include <QtGui/QColor>

#include "pathlab/charts/Palette.h"
#include "pathlab/charts/Statistics.h"

QT_FORWARD_DECLARE_CLASS(QChart)

namespace pathlab::charts
{

/// One planner's values of one metric: one box in a box plot.
struct MetricSamples
{
    std::string label;           ///< shown under the box (the planner's name)
    std::optional<Rgba> color;   ///< unset: plannerColors() of all labels of the chart, in order
    std::vector<double> values;  ///< one per successful run; non-finite values are ignored; may be empty
};

/// A box plot: one box per series, in order, on a category x axis.
struct BoxPlotSpec
{
    std::string title;       ///< chart title, e.g. "Planning time — paper/case1"
    std::string valueLabel;  ///< y axis quantity, e.g. "Planning time"; empty: the title
    std::string unit;        ///< y axis unit, e.g. "s"; the axis reads "Planning time (s)"; empty: no unit
    std::vector<MetricSamples> series;
    /// Logarithmic y axis (base 10), for metrics spanning decades such as planning time. Values <= 0 cannot be
    /// shown on it and are ignored like non-finite ones. The axis title gets ", log scale".
    bool logScale = false;
    WhiskerRule whiskers = WhiskerRule::Tukey;  ///< outliers are drawn as circles beyond Tukey whiskers
    bool showCounts = true;                     ///< add "n = 20" (or "no data") under each label
};

/// One bar of a bar chart.
struct BarValue
{
    std::string label;          ///< category under the bar (the planner's name)
    double value = 0.0;         ///< bar height; non-finite: no bar, label "no data"
    std::optional<Rgba> color;  ///< unset: plannerColors() of all labels of the chart, in order
};

/// A bar chart with one coloured bar per category, e.g. success rate per planner.
struct BarChartSpec
{
    std::string title;
    std::string valueLabel;  ///< y axis quantity; empty: the title
    std::string unit;        ///< y axis unit, e.g. "%"
    std::vector<BarValue> bars;
    std::optional<double> maxValue;    ///< fixed top of the y axis (e.g. 100 for a percentage); else from data
    std::string valueFormat = "%.3g";  ///< printf format of the value shown under each label; empty: none
};

/// Converts to QColor.
QColor toQColor(const Rgba &color);

/// The box numbers makeBoxPlotChart() draws for @p samples under @p spec's rules (log scale drops values
/// <= 0). Exposed so summaries and tests use exactly what the plot shows.
BoxStats boxStatsFor(const BoxPlotSpec &spec, const MetricSamples &samples);

/// A box plot chart: one QBoxPlotSeries holding one QBoxSet per series (label = the series' label, values
/// (lowerExtreme, lowerQuartile, median, upperQuartile, upperExtreme) from boxStatsFor()), a
/// QBarCategoryAxis x axis with the labels and a QValueAxis y axis titled with the unit.
/// With `logScale` the box sets hold log10 of those numbers and the y axis is a QCategoryAxis whose ticks
/// are labelled in the unit at 1-2-5 steps (QLogValueAxis labels only powers of ten, too few for data
/// within one decade); boxes land exactly where a log axis would put them.
/// Outliers, and the value of a series with a single value, are one QScatterSeries per planner that has any. An empty series keeps its label and gets an
/// invisible box set, so categories stay aligned. The caller owns the chart (a QChartView takes it over).
QChart *makeBoxPlotChart(const BoxPlotSpec &spec);

/// A bar chart: a QStackedBarSeries with one QBarSet per bar, each non-zero only in its own category, so every
/// bar is centred, full width and in its own colour. The caller owns the chart.
QChart *makeBarChart(const BarChartSpec &spec);

/// Turns the category (planner) labels of @p chart by 0, -45 or -90 degrees so they fit side by side at a
/// chart width of @p widthPx. The make functions fit them for 900 px and renderChart() for its size; a
/// view that resizes the chart much may call it again.
void fitCategoryLabels(QChart *chart, int widthPx);

}  // namespace pathlab::charts
