#pragma once
/// @file
/// Rendering charts to PNG without a display, for the CLI's reports.
///
/// The CLI has no Qt event loop and no window system: ensureApplication() creates a QApplication on the
/// "offscreen" platform when there is none, so writeBoxPlotPng() can be called straight from a plain main().
/// Qt's widgets are single-threaded: call everything here on one thread, the first caller's (normally
/// main()); other threads get ChartError.

#include <filesystem>
#include <stdexcept>
#include <string>

#include <QtCore/QSize>
#include <QtCore/qglobal.h>

#include "pathlab/charts/Charts.h"

QT_FORWARD_DECLARE_CLASS(QApplication)
QT_FORWARD_DECLARE_CLASS(QChart)
QT_FORWARD_DECLARE_CLASS(QImage)

namespace pathlab::charts
{

/// Everything this module reports goes through this exception; the message names the file concerned.
class ChartError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// The running QApplication, created if there is none. Creating one sets QT_QPA_PLATFORM=offscreen first,
/// unless the user chose a platform (QT_QPA_PLATFORM already set), so no display is needed. The application
/// created here lives until the process exits. Throws ChartError if a QCoreApplication or QGuiApplication
/// that is not a QApplication exists (Qt Charts needs widgets), or when called on another thread than the
/// application's.
QApplication &ensureApplication();

/// @p chart drawn antialiased into a white @p size image (device pixels). A chart that is not in a scene is
/// laid out at @p size for this and handed back unchanged in ownership; a chart shown in a view is drawn as it
/// is, scaled to @p size.
QImage renderChart(QChart *chart, QSize size = {900, 540});

/// renderChart() written as PNG to @p path, atomically (a temporary file in the same folder renamed over
/// @p path, so a reader never sees half a file). Creates missing parent folders. Throws ChartError.
void renderChartToPng(QChart *chart, const std::filesystem::path &path, QSize size = {900, 540});

/// makeBoxPlotChart(@p spec) rendered to @p path (see renderChartToPng()); safe from a non-Qt program.
void writeBoxPlotPng(const BoxPlotSpec &spec, const std::filesystem::path &path, QSize size = {900, 540});

/// makeBarChart(@p spec) rendered to @p path (see renderChartToPng()); safe from a non-Qt program.
void writeBarChartPng(const BarChartSpec &spec, const std::filesystem::path &path, QSize size = {900, 540});

}  // namespace pathlab::charts
