// The viewport's geometry without GL: the ray through a pixel passes through the world point that projects
// there, ray-primitive intersection (picking) and ray-plane intersection (dragging).
#include <QtTest/QTest>

#include "GuiTestSupport.h"
#include "Viewport.h"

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
};

PATHLAB_GUI_TEST_MAIN(ViewTest)
#include "test_gui_view.moc"
