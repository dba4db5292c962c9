// The main window on a laptop screen (issue 19, item 2): CTest runs this program under Xvfb at 1280x720, and at
// 1366x768 with QT_SCALE_FACTOR=1.25. The first window fits the screen, selecting the start or goal does not
// push it wider, every dock keeps a usable size, and long parameter names elide instead of widening the dock.
#include <QtGui/QScreen>
#include <QtTest/QTest>
#include <QtWidgets/QComboBox>
#include <QtWidgets/QDockWidget>
#include <QtWidgets/QLabel>

#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "ParamEditor.h"
#include "PlanningPanel.h"
#include "Viewport.h"

using namespace pathlab;
using namespace pathlab::gui;

namespace
{

QString sizeText(const QSize &s)
{
    return QStringLiteral("%1x%2").arg(s.width()).arg(s.height());
}

}  // namespace

class LaptopTest : public QObject
{
    Q_OBJECT
private:
    MainWindow *window_ = nullptr;
    QRect screen_;

    void checkFits(const char *state)
    {
        QTest::qWait(100);
        const QSize frame = window_->frameGeometry().size();
        QVERIFY2(frame.width() <= screen_.width() && frame.height() <= screen_.height(),
                 qPrintable(QStringLiteral("%1: window %2 on a %3 screen")
                                .arg(QLatin1String(state), sizeText(frame), sizeText(screen_.size()))));
        const QSize minimum = window_->minimumSizeHint().expandedTo(window_->minimumSize());
        QVERIFY2(minimum.width() <= screen_.width() && minimum.height() <= screen_.height(),
                 qPrintable(QStringLiteral("%1: minimum size %2 on a %3 screen")
                                .arg(QLatin1String(state), sizeText(minimum), sizeText(screen_.size()))));
        QVERIFY2(
            window_->viewport()->width() >= 360 && window_->viewport()->height() >= 220,
            qPrintable(
                QStringLiteral("%1: viewport %2").arg(QLatin1String(state), sizeText(window_->viewport()->size()))));
        for (QDockWidget *dock : window_->docks())
        {
            if (dock->visibleRegion().isEmpty())
                continue;  // behind another dock's tab
            QVERIFY2(dock->width() >= 160 && dock->height() >= 120,
                     qPrintable(QStringLiteral("%1: dock %2 is %3")
                                    .arg(QLatin1String(state), dock->windowTitle(), sizeText(dock->size()))));
        }
    }

private slots:
    void initTestCase()
    {
        qInfo("screen %s, scale factor %s", qPrintable(sizeText(QGuiApplication::primaryScreen()->size())),
              qPrintable(qEnvironmentVariable("QT_SCALE_FACTOR", QStringLiteral("1"))));
        screen_ = QGuiApplication::primaryScreen()->availableGeometry();
        window_ = new MainWindow;  // no resize: the window sizes itself to the screen
        window_->setPromptsEnabled(false);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_));
        QVERIFY(window_->openFile(test::paperScene("bezier_case1")));
    }

    void cleanupTestCase()
    {
        delete window_;
    }

    void firstWindowFitsTheScreen()
    {
        checkFits("first window");
        // Sized to the screen, not left small in a corner.
        QVERIFY(window_->width() >= screen_.width() * 3 / 4);
    }

    void selectingAnEndpointKeepsItThere()
    {
        window_->select({Selection::Kind::Start});
        checkFits("Start selected");
        window_->select({Selection::Kind::Goal});
        checkFits("Goal selected");
        window_->select({Selection::Kind::Obstacle, 0});
        checkFits("obstacle selected");
        window_->select({});
    }

    void longParameterNamesElide()
    {
        PlanningPanel *planning = window_->planning();
        QVERIFY(planning->setPlanner(QStringLiteral("BKPIECE1")));
        checkFits("BKPIECE1 chosen");
        QLabel *label = nullptr;
        for (QLabel *l : planning->paramEditor()->findChildren<QLabel *>())
            if (l->toolTip().contains(QStringLiteral("failed_expansion_score_factor")))
                label = l;
        QVERIFY(label != nullptr);
        const int needed = label->fontMetrics().horizontalAdvance(QStringLiteral("failed_expansion_score_factor"));
        QVERIFY2(label->sizeHint().width() < needed, "the full name sets the dock's width");
        if (label->width() < needed)
            QVERIFY2(label->text() != QStringLiteral("failed_expansion_score_factor"), "clipped, not elided");
        QVERIFY(planning->width() <= window_->width() / 2);
        QVERIFY(planning->setPlanner(QStringLiteral("RRTConnect")));
    }
};

PATHLAB_GUI_TEST_MAIN(LaptopTest)
#include "test_gui_laptop.moc"
