// The property panel as a user types into it: refused tool targets, what a sphere shows, typed joint values and
// the tool's orientation. No display needed.
#include <cmath>

#include <QtTest/QTest>
#include <QtWidgets/QDoubleSpinBox>
#include <QtWidgets/QLabel>
#include <QtWidgets/QSlider>

#include "GuiTestSupport.h"
#include "PropertyPanel.h"
#include "SceneDocument.h"

using namespace pathlab;
using namespace pathlab::gui;

class PanelsTest : public QObject
{
    Q_OBJECT
private:
    template <class T>
    static T *field(PropertyPanel &panel, const char *name)
    {
        auto *w = panel.findChild<T *>(QString::fromLatin1(name));
        if (w == nullptr)
            qFatal("no field %s", name);
        return w;
    }

private slots:
    // Issue 19, item 5: a refused tool target leaves the fields on the goal that is, and the error goes with
    // the next change.
    void refusedToolTargetShowsTheGoalThatIs()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        PropertyPanel panel(&doc);
        panel.setSelection({Selection::Kind::Goal});
        auto *z = field<QDoubleSpinBox>(panel, "tool2");
        auto *status = field<QLabel>(panel, "ikStatus");
        const double before = z->value();
        QVERIFY(std::abs(before - 280.0) < 0.01);
        const std::vector<double> goal = doc.endpointJoints(Endpoint::Goal);
        z->setValue(2000.0);  // out of reach
        QCOMPARE(doc.endpointJoints(Endpoint::Goal), goal);
        QVERIFY2(std::abs(z->value() - before) < 0.01, qPrintable(QString::number(z->value())));
        QVERIFY(!status->text().isEmpty());
        // A reachable edit, then Undo: the fields follow and the old error is gone.
        z->setValue(300.0);
        QVERIFY(doc.endpointJoints(Endpoint::Goal) != goal);
        QVERIFY(status->text().isEmpty());
        z->setValue(2000.0);
        QVERIFY(!status->text().isEmpty());
        doc.undoStack()->undo();
        QCOMPARE(doc.endpointJoints(Endpoint::Goal), goal);
        QVERIFY(std::abs(z->value() - before) < 0.01);
        QVERIFY2(status->text().isEmpty(), qPrintable(status->text()));
    }

    // Issue 19, "what users expect": a joint value typed beside its slider sets that joint (degrees), one undo step.
    void typedJointValueSetsTheJoint()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        PropertyPanel panel(&doc);
        panel.setSelection({Selection::Kind::Start});
        const std::vector<double> before = doc.endpointJoints(Endpoint::Start);
        auto *base = field<QDoubleSpinBox>(panel, "jointValue0");
        QVERIFY(std::abs(base->value() - before[0] * 180.0 / M_PI) < 0.06);
        base->setValue(30.0);
        const std::vector<double> after = doc.endpointJoints(Endpoint::Start);
        QVERIFY(std::abs(after[0] - 30.0 * M_PI / 180.0) < 1e-9);
        for (std::size_t j = 1; j < after.size(); ++j)
            QCOMPARE(after[j], before[j]);
        QCOMPARE(panel.jointSliders()[0]->value(),
                 static_cast<int>(
                     std::lround((after[0] - doc.problem()->robot().joints()[0].lower) /
                                 (doc.problem()->robot().joints()[0].upper - doc.problem()->robot().joints()[0].lower) *
                                 panel.jointSliders()[0]->maximum())));
        doc.undoStack()->undo();
        QCOMPARE(doc.endpointJoints(Endpoint::Start), before);
    }

    // Issue 19, item 10: a sphere has no orientation to edit.
    void sphereShowsNoOrientation()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        PropertyPanel panel(&doc);
        panel.show();
        const int sphere = doc.addObstacle(ShapeKind::Sphere);
        panel.setSelection({Selection::Kind::Obstacle, sphere});
        QVERIFY(!field<QDoubleSpinBox>(panel, "rpy0")->isVisible());
        QVERIFY(!field<QDoubleSpinBox>(panel, "rpy2")->isVisible());
        panel.setSelection({Selection::Kind::Obstacle, 0});  // a box has one
        QVERIFY(field<QDoubleSpinBox>(panel, "rpy0")->isVisible());
        panel.hide();
    }
};

PATHLAB_GUI_TEST_MAIN(PanelsTest)
#include "test_gui_panels.moc"
