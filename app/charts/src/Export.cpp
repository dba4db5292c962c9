#include "pathlab/charts/Export.h"

#include <memory>
#include <system_error>

#include <QtCharts/QChart>
#include <QtCore/QFile>
#include <QtCore/QSaveFile>
#include <QtCore/QThread>
#include <QtGui/QImage>
#include <QtGui/QPainter>
#include <QtWidgets/QApplication>
#include <QtWidgets/QGraphicsScene>
#include <QtWidgets/QGraphicsLayout>

namespace pathlab::charts
{

namespace
{

// argc/argv must outlive the QApplication (Qt keeps references to them).
int gArgc = 1;
char gArgv0[] = "pathlab";
char *gArgv[] = {gArgv0, nullptr};

QtMessageHandler gPreviousHandler = nullptr;

// Drops the one warning every headless start prints (no XDG_RUNTIME_DIR on servers and in CI), which would
// otherwise land in the CLI's plain-text or JSON-lines output; everything else goes on unchanged.
void quietStartupHandler(QtMsgType type, const QMessageLogContext &context, const QString &message)
{
    if (type == QtWarningMsg && message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set")))
        return;
    if (gPreviousHandler != nullptr)
        gPreviousHandler(type, context, message);
}

void requireAppThread(const QCoreApplication &app)
{
    if (QThread::currentThread() != app.thread())
        throw ChartError(
            "pathlab::charts: called on a thread other than the QApplication's; Qt widgets and charts "
            "are single-threaded");
}

}  // namespace

QApplication &ensureApplication()
{
    if (QCoreApplication *core = QCoreApplication::instance())
    {
        auto *app = qobject_cast<QApplication *>(core);
        if (app == nullptr)
            throw ChartError(
                "pathlab::charts: a QCoreApplication or QGuiApplication exists, but Qt Charts needs a "
                "QApplication");
        requireAppThread(*app);
        return *app;
    }
    // Only when the user chose no platform: an explicit QT_QPA_PLATFORM (xcb, wayland, ...) is respected.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    // Never deleted: it must outlive every chart, and destroying Qt's application from a static destructor
    // (after Qt's own globals may be gone) is unsafe. Still reachable, so leak checkers stay quiet.
    static QApplication *app = nullptr;
    gPreviousHandler = qInstallMessageHandler(quietStartupHandler);
    app = new QApplication(gArgc, gArgv);
    qInstallMessageHandler(gPreviousHandler);
    return *app;
}

QImage renderChart(QChart *chart, QSize size)
{
    ensureApplication();
    if (chart == nullptr)
        throw ChartError("pathlab::charts::renderChart: no chart");
    if (size.width() <= 0 || size.height() <= 0)
        throw ChartError("pathlab::charts::renderChart: empty size");
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    const QRectF target(QPointF(0, 0), QSizeF(size));

    if (QGraphicsScene *shown = chart->scene())
    {
        // In someone's view: draw it as laid out there, without moving or resizing it.
        shown->render(&painter, target, chart->sceneBoundingRect());
        return image;
    }
    fitCategoryLabels(chart, size.width());
    QGraphicsScene scene;
    scene.addItem(chart);
    chart->setGeometry(target);
    // Lay the chart out now: there is no event loop to deliver the pending LayoutRequest.
    if (QGraphicsLayout *layout = chart->layout())
        layout->activate();
    QCoreApplication::sendPostedEvents();
    scene.setSceneRect(target);
    scene.render(&painter, target, target);
    painter.end();
    scene.removeItem(chart);  // the caller keeps the chart; the scene must not delete it
    return image;
}

void renderChartToPng(QChart *chart, const std::filesystem::path &path, QSize size)
{
    const QImage image = renderChart(chart, size);
    std::error_code ec;
    if (path.has_parent_path())
        std::filesystem::create_directories(path.parent_path(), ec);
    if (ec)
        throw ChartError("cannot create folder " + path.parent_path().string() + ": " + ec.message());
    // QSaveFile writes a temporary file beside the target and renames it over the target on commit().
    QSaveFile file(QFile::decodeName(path.c_str()));
    if (!file.open(QIODevice::WriteOnly))
        throw ChartError("cannot write " + path.string() + ": " + file.errorString().toStdString());
    if (!image.save(&file, "PNG"))
    {
        file.cancelWriting();
        throw ChartError("cannot encode PNG for " + path.string());
    }
    if (!file.commit())
        throw ChartError("cannot write " + path.string() + ": " + file.errorString().toStdString());
}

void writeBoxPlotPng(const BoxPlotSpec &spec, const std::filesystem::path &path, QSize size)
{
    const std::unique_ptr<QChart> chart(makeBoxPlotChart(spec));
    renderChartToPng(chart.get(), path, size);
}

void writeBarChartPng(const BarChartSpec &spec, const std::filesystem::path &path, QSize size)
{
    const std::unique_ptr<QChart> chart(makeBarChart(spec));
    renderChartToPng(chart.get(), path, size);
}

}  // namespace pathlab::charts
