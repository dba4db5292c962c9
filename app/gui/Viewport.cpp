#include "Viewport.h"

#include <algorithm>
#include <cmath>

#include <QtGui/QMouseEvent>
#include <QtGui/QOpenGLContext>
#include <QtGui/QSurfaceFormat>
#include <QtGui/QWheelEvent>

namespace pathlab::gui
{

Ray rayThroughPixel(const render::Camera &camera, double x, double y, int width, int height)
{
    const Eigen::Matrix4d inverse = camera.viewProjectionMatrix(width, height).inverse();
    const double nx = 2.0 * x / std::max(width, 1) - 1.0;
    const double ny = 1.0 - 2.0 * y / std::max(height, 1);
    auto unproject = [&](double z)
    {
        const Eigen::Vector4d p = inverse * Eigen::Vector4d(nx, ny, z, 1.0);
        return Eigen::Vector3d(p.head<3>() / p.w());
    };
    const Eigen::Vector3d near = unproject(-1.0);
    const Eigen::Vector3d far = unproject(1.0);
    return {near, (far - near).normalized()};
}

std::optional<double> intersect(const Ray &ray, const render::Primitive &primitive)
{
    const Eigen::Isometry3d toLocal = primitive.pose.inverse();
    const Eigen::Vector3d o = toLocal * ray.origin;
    const Eigen::Vector3d d = toLocal.linear() * ray.direction;
    if (primitive.shape == render::Shape::Sphere)
    {
        const double b = o.dot(d);
        const double c = o.squaredNorm() - primitive.radius * primitive.radius;
        const double disc = b * b - c;
        if (disc < 0.0)
            return std::nullopt;
        const double t = -b - std::sqrt(disc);
        const double t2 = -b + std::sqrt(disc);
        if (t2 < 0.0)
            return std::nullopt;
        return t >= 0.0 ? t : t2;
    }
    const Eigen::Vector3d half = primitive.shape == render::Shape::Box ?
                                     Eigen::Vector3d(0.5 * primitive.size) :
                                     Eigen::Vector3d(primitive.radius, primitive.radius, 0.5 * primitive.length);
    // Slab test.
    double tMin = -std::numeric_limits<double>::infinity();
    double tMax = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
    {
        if (std::abs(d[i]) < 1e-12)
        {
            if (std::abs(o[i]) > half[i])
                return std::nullopt;
            continue;
        }
        double t1 = (-half[i] - o[i]) / d[i];
        double t2 = (half[i] - o[i]) / d[i];
        if (t1 > t2)
            std::swap(t1, t2);
        tMin = std::max(tMin, t1);
        tMax = std::min(tMax, t2);
        if (tMin > tMax)
            return std::nullopt;
    }
    if (tMax < 0.0)
        return std::nullopt;
    return tMin >= 0.0 ? tMin : tMax;
}

std::optional<Eigen::Vector3d> intersectPlane(const Ray &ray, const Eigen::Vector3d &point,
                                              const Eigen::Vector3d &normal)
{
    const double denom = normal.dot(ray.direction);
    if (std::abs(denom) < 1e-9)
        return std::nullopt;
    const double t = normal.dot(point - ray.origin) / denom;
    if (t < 0.0)
        return std::nullopt;
    return ray.origin + t * ray.direction;
}

Viewport::Viewport(QWidget *parent) : QOpenGLWidget(parent)
{
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
}

Viewport::~Viewport()
{
    releaseGl();
}

void Viewport::installSurfaceFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    QSurfaceFormat::setDefaultFormat(format);
}

void Viewport::releaseGl()
{
    if (!renderer_.isInitialized() || context() == nullptr)
        return;
    makeCurrent();
    renderer_.releaseGl();
    doneCurrent();
}

QString Viewport::glDescription() const
{
    if (!renderer_.isInitialized())
        return glError_.isEmpty() ? tr("OpenGL not initialised") : glError_;
    return QString::fromStdString(renderer_.glInfo().renderer + " / " + renderer_.glInfo().version);
}

void Viewport::initializeGL()
{
    // The renderer's GL objects must go before Qt destroys the context (e.g. when the widget is re-parented
    // into a floating dock).
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGl, Qt::UniqueConnection);
    try
    {
        QOpenGLContext *ctx = context();
        renderer_.initialize([ctx](const char *name)
                             { return reinterpret_cast<render::GlProc>(ctx->getProcAddress(name)); });
        glError_.clear();
    }
    catch (const std::exception &e)
    {
        glError_ = tr("OpenGL 3.3 core is not available: %1").arg(QString::fromUtf8(e.what()));
        emit glFailed(glError_);
    }
}

void Viewport::paintGL()
{
    if (!renderer_.isInitialized())
        return;
    if (fitPending_)
    {
        fitToScene();
        fitPending_ = false;
    }
    const qreal dpr = devicePixelRatioF();
    renderer_.setPixelRatio(static_cast<float>(dpr));
    renderer_.setScene(scene_);
    renderer_.setCamera(camera_);
    renderer_.render(static_cast<int>(defaultFramebufferObject()), static_cast<int>(width() * dpr),
                     static_cast<int>(height() * dpr));
}

void Viewport::setRenderScene(render::Scene scene, bool fit)
{
    scene_ = std::move(scene);
    if (fit)
        fitPending_ = true;
    update();
}

void Viewport::setCamera(const render::Camera &camera)
{
    camera_ = camera;
    fitPending_ = false;
    update();
}

void Viewport::setPreset(render::CameraPreset preset)
{
    const double aspect = static_cast<double>(std::max(width(), 1)) / std::max(height(), 1);
    camera_ = framing_ ? framing_(std::string(render::toString(preset)), aspect) :
                         render::Camera::preset(preset, render::sceneBounds(scene_), aspect);
    fitPending_ = false;
    update();
}

void Viewport::fitToScene()
{
    const double aspect = static_cast<double>(std::max(width(), 1)) / std::max(height(), 1);
    if (framing_)
    {
        camera_ = framing_(std::string(), aspect);
        update();
        return;
    }
    const render::Bounds bounds = render::sceneBounds(scene_);
    if (bounds.isEmpty())
        return;
    camera_.fitToBounds(bounds, aspect);
    update();
}

void Viewport::updateClipping()
{
    const double distance = (camera_.eye - camera_.target).norm();
    const double radius = std::max(render::sceneBounds(scene_).radius(), 1e-3);
    camera_.nearClip = std::max(1e-4, (distance - 4.0 * radius) * 0.5);
    camera_.nearClip = std::min(camera_.nearClip, distance * 0.1);
    camera_.farClip = distance + 8.0 * radius;
}

void Viewport::orbit(double dxPx, double dyPx)
{
    const Eigen::Vector3d d = camera_.eye - camera_.target;
    const double distance = d.norm();
    double yaw = std::atan2(d.y(), d.x()) * 180.0 / M_PI;
    double pitch = std::asin(std::clamp(d.z() / distance, -1.0, 1.0)) * 180.0 / M_PI;
    yaw -= 0.4 * dxPx;
    pitch = std::clamp(pitch + 0.4 * dyPx, -89.0, 89.0);
    const render::Camera next = render::Camera::orbit(camera_.target, yaw, pitch, distance, camera_.fovYDeg);
    camera_.eye = next.eye;
    camera_.up = next.up;
    updateClipping();
}

void Viewport::pan(double dxPx, double dyPx)
{
    const Eigen::Vector3d forward = (camera_.target - camera_.eye).normalized();
    const Eigen::Vector3d right = forward.cross(camera_.up).normalized();
    const Eigen::Vector3d up = right.cross(forward);
    const double distance = (camera_.eye - camera_.target).norm();
    const double perPixel = 2.0 * distance * std::tan(camera_.fovYDeg * M_PI / 360.0) / std::max(height(), 1);
    const Eigen::Vector3d shift = (-dxPx * right + dyPx * up) * perPixel;
    camera_.eye += shift;
    camera_.target += shift;
}

void Viewport::zoom(double steps)
{
    const Eigen::Vector3d d = camera_.eye - camera_.target;
    camera_.eye = camera_.target + d * std::pow(0.88, steps);
    camera_.orthoHeight *= std::pow(0.88, steps);
    updateClipping();
}

std::optional<Eigen::Vector3d> Viewport::dragPoint(const QPointF &pos) const
{
    const Ray ray = rayThroughPixel(camera_, pos.x(), pos.y(), width(), height());
    if (dragPlane_ == DragPlane::Horizontal)
        return intersectPlane(ray, anchorStart_, Eigen::Vector3d::UnitZ());
    // A vertical plane through the anchor, facing the camera as squarely as a vertical plane can.
    Eigen::Vector3d normal = camera_.eye - anchorStart_;
    normal.z() = 0.0;
    if (normal.norm() < 1e-9)
        return std::nullopt;
    return intersectPlane(ray, anchorStart_, normal.normalized());
}

void Viewport::mousePressEvent(QMouseEvent *event)
{
    pressPos_ = lastPos_ = event->position();
    moved_ = false;
    const bool ctrl = (event->modifiers() & Qt::ControlModifier) != 0;
    const bool shift = (event->modifiers() & Qt::ShiftModifier) != 0;
    if (event->button() == Qt::LeftButton && ctrl && anchor_)
    {
        dragPlane_ = shift && !planar_ ? DragPlane::Vertical : DragPlane::Horizontal;
        anchorStart_ = *anchor_;
        const auto p = dragPoint(event->position());
        if (p)
        {
            dragStart_ = *p;
            mode_ = Mode::Drag;
            return;
        }
    }
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && shift))
        mode_ = Mode::Pan;
    else if (event->button() == Qt::LeftButton)
        mode_ = Mode::Orbit;
}

void Viewport::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF delta = event->position() - lastPos_;
    lastPos_ = event->position();
    if ((event->position() - pressPos_).manhattanLength() > 3.0)
        moved_ = true;
    switch (mode_)
    {
        case Mode::Orbit:
            orbit(delta.x(), delta.y());
            update();
            break;
        case Mode::Pan:
            pan(delta.x(), delta.y());
            update();
            break;
        case Mode::Drag:
            if (const auto p = dragPoint(event->position()))
            {
                Eigen::Vector3d next = anchorStart_ + (*p - dragStart_);
                if (dragPlane_ == DragPlane::Vertical)
                    next.head<2>() = anchorStart_.head<2>();
                emit dragMoved(next, false);
            }
            break;
        case Mode::None:
            break;
    }
}

void Viewport::mouseReleaseEvent(QMouseEvent *event)
{
    if (mode_ == Mode::Drag)
    {
        if (const auto p = dragPoint(event->position()); p && moved_)
        {
            Eigen::Vector3d next = anchorStart_ + (*p - dragStart_);
            if (dragPlane_ == DragPlane::Vertical)
                next.head<2>() = anchorStart_.head<2>();
            emit dragMoved(next, true);
        }
    }
    else if (!moved_ && event->button() == Qt::LeftButton)
    {
        // A click: the nearest primitive under the cursor that has a name (robot links, obstacles, markers).
        const Ray ray = rayThroughPixel(camera_, event->position().x(), event->position().y(), width(), height());
        double best = std::numeric_limits<double>::infinity();
        QString hit;
        for (const render::Primitive &p : scene_.primitives)
        {
            if (p.name.empty() || p.ghost)
                continue;
            if (const auto t = intersect(ray, p); t && *t < best)
            {
                best = *t;
                hit = QString::fromStdString(p.name);
            }
        }
        emit primitiveClicked(hit);
    }
    mode_ = Mode::None;
}

void Viewport::wheelEvent(QWheelEvent *event)
{
    zoom(event->angleDelta().y() / 120.0);
    update();
}

}  // namespace pathlab::gui
