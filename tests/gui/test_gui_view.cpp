// The viewport's geometry without GL: the ray through a pixel passes through the world point that projects
// there, ray-primitive intersection (picking) and ray-plane intersection (dragging); and the colours every view
// uses (one palette for plots and 3D views, red kept for collisions).
#include <QtGui/QColor>
#include <QtTest/QTest>

#include "GuiTestSupport.h"
#include "Viewport.h"
#include "pathlab/charts/Palette.h"
#include "pathlab/view/SceneView.h"

namespace
{

// True for a colour a user reads as the collision red (0xe53935): a saturated hue within 25 degrees of red.
bool readsAsRed(float r, float g, float b)
{
    const QColor c = QColor::fromRgbF(r, g, b);
    const int hue = c.hsvHue();
    return c.hsvSaturationF() > 0.45F && c.valueF() > 0.35F && (hue <= 25 || hue >= 335);
}

}  // namespace

using namespace pathlab;
using namespace pathlab::gui;

class ViewTest : public QObject
{
    Q_OBJECT
private slots:
    void rayThroughAProjectedPointHitsIt()
    {
        const render::Camera camera = render::Camera::orbit(Eigen::Vector3d(0.2, 0.1, 0.1), -60.0, 30.0, 1.5);
        for (const Eigen::Vector3d &p :
             {Eigen::Vector3d(0.2, 0.1, 0.1), Eigen::Vector3d(0.35, -0.05, 0.3), Eigen::Vector3d(0.0, 0.3, 0.0)})
        {
            const auto pixel = camera.project(p, 800, 600);
            QVERIFY(pixel.has_value());
            const Ray ray = rayThroughPixel(camera, pixel->x(), pixel->y(), 800, 600);
            const Eigen::Vector3d toPoint = p - ray.origin;
            const double off = (toPoint - toPoint.dot(ray.direction) * ray.direction).norm();
            QVERIFY2(off < 1e-6, qPrintable(QString::number(off)));
        }
    }

    void picksBoxesSpheresAndCylinders()
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
        const Ray ray{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
        const auto box = intersect(ray, render::makeBox(Eigen::Vector3d(0.2, 0.2, 0.2), pose, {}));
        QVERIFY(box && std::abs(*box - 0.9) < 1e-12);
        const auto sphere = intersect(ray, render::makeSphere(0.25, pose, {}));
        QVERIFY(sphere && std::abs(*sphere - 0.75) < 1e-12);
        const auto cylinder = intersect(ray, render::makeCylinder(0.05, 1.0, pose, {}));
        QVERIFY(cylinder && std::abs(*cylinder - 0.95) < 1e-12);
        // A rotated box: 45° about z, its corner faces the ray.
        Eigen::Isometry3d turned = pose;
        turned.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const auto corner = intersect(ray, render::makeBox(Eigen::Vector3d(0.2, 0.2, 0.2), turned, {}));
        QVERIFY(corner && std::abs(*corner - (1.0 - 0.1 * std::sqrt(2.0))) < 1e-12);
        // Misses: beside, and behind the ray's origin.
        const Ray beside{Eigen::Vector3d(0, 0.5, 0), Eigen::Vector3d::UnitX()};
        QVERIFY(!intersect(beside, render::makeBox(Eigen::Vector3d(0.2, 0.2, 0.2), pose, {})));
        const Ray away{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX()};
        QVERIFY(!intersect(away, render::makeSphere(0.25, pose, {})));
    }

    void dragPlaneIntersection()
    {
        const Ray down{Eigen::Vector3d(0.3, 0.2, 1.0), Eigen::Vector3d(0.0, 0.0, -1.0)};
        const auto hit = intersectPlane(down, Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d::UnitZ());
        QVERIFY(hit && (*hit - Eigen::Vector3d(0.3, 0.2, 0.1)).norm() < 1e-12);
        const Ray flat{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::UnitX()};
        QVERIFY(!intersectPlane(flat, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
    }

    // Issue 19, item 9: red means a collision, and the plots and the 3D views agree on every planner colour.
    void paletteKeepsRedForCollisions()
    {
        QVERIFY(readsAsRed(0.898F, 0.224F, 0.208F));  // the collision red itself: the check can fail
        for (std::size_t i = 0; i < charts::kPaletteSize; ++i)
        {
            const charts::Rgba c = charts::paletteColor(i);
            const render::Rgba r = render::paletteColor(i);
            QVERIFY2(c.r == r.r && c.g == r.g && c.b == r.b, qPrintable(QString::number(i)));
            QVERIFY2(!readsAsRed(c.r, c.g, c.b), qPrintable(QStringLiteral("palette colour %1 reads as red").arg(i)));
        }
        for (const char *planner : {"RRTstar", "KPIECE1", "PRM", "EST", "SBL", "LazyPRMstar"})
        {
            const render::Rgba c = view::plannerColor(planner);
            QVERIFY2(!readsAsRed(c.r, c.g, c.b), planner);
        }
        // Obstacles are not drawn in collision red either.
        const auto problem = core::PlanningProblem::load(test::paperScene("bezier_case1"));
        const render::Scene scene = view::makeRenderScene(problem, {});
        for (const render::Primitive &p : scene.primitives)
            if (p.name == "obstacle1")
                QVERIFY2(!readsAsRed(p.color.r, p.color.g, p.color.b), "obstacles read as colliding");
    }
};

PATHLAB_GUI_TEST_MAIN(ViewTest)
#include "test_gui_view.moc"
