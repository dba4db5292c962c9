#pragma once
/// @file
/// The 3D viewport: a QOpenGLWidget that draws a render::Scene with the renderer the CLI uses. Mouse: left drag
/// orbits, middle drag or Shift+left drag pans, the wheel zooms; a click picks the object under the cursor;
/// Ctrl+left drag moves the selected object in the horizontal plane through it, Ctrl+Shift+left drag moves it
/// up and down.

#include <functional>
#include <optional>
#include <string>

#include <QtOpenGLWidgets/QOpenGLWidget>

#include "pathlab/render/Camera.h"
#include "pathlab/render/Renderer.h"
#include "pathlab/render/Scene.h"

namespace pathlab::gui
{

/// A ray in world coordinates (direction normalised).
struct Ray
{
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

/// The ray through pixel (@p x, @p y) (logical pixels from the top-left) of a @p width x @p height view.
Ray rayThroughPixel(const render::Camera &camera, double x, double y, int width, int height);
/// Distance along @p ray to @p primitive (exact for boxes and spheres, the bounding box for cylinders), or
/// nullopt when the ray misses it.
std::optional<double> intersect(const Ray &ray, const render::Primitive &primitive);
/// Where @p ray meets the plane through @p point with normal @p normal; nullopt when parallel or behind.
std::optional<Eigen::Vector3d> intersectPlane(const Ray &ray, const Eigen::Vector3d &point,
                                              const Eigen::Vector3d &normal);

/// How a drag in the view moves the selected object.
enum class DragPlane
{
    Horizontal,  ///< in the plane z = anchor.z
    Vertical     ///< along z only
};

class Viewport : public QOpenGLWidget
{
    Q_OBJECT
public:
    explicit Viewport(QWidget *parent = nullptr);
    ~Viewport() override;

    /// The GL 3.3 core format the renderer needs; set as the default before the QApplication exists.
    static void installSurfaceFormat();

    /// Replaces what is drawn. @p fit refits the camera (a newly opened scene).
    void setRenderScene(render::Scene scene, bool fit = false);
    const render::Scene &renderScene() const
    {
        return scene_;
    }
    const render::Camera &camera() const
    {
        return camera_;
    }
    void setCamera(const render::Camera &camera);
    void setPreset(render::CameraPreset preset);
    /// Fits the camera to the scene: the framing function's default view when set, else the current direction.
    void fitToScene();
    /// How presets and fits frame the scene (PathLab: view::cameraFor, so the view matches `pathlab render`):
    /// view name ("iso", "top", ..., empty for the scene's default) and aspect to camera.
    using Framing = std::function<render::Camera(const std::string &view, double aspect)>;
    void setFraming(Framing framing)
    {
        framing_ = std::move(framing);
    }
    /// Where a Ctrl-drag starts from (the selected object's position); unset disables dragging.
    void setDragAnchor(const std::optional<Eigen::Vector3d> &anchor)
    {
        anchor_ = anchor;
    }
    /// True when drags are confined to the plane z = 0 (planar scenes): Ctrl+Shift does nothing then.
    void setPlanar(bool planar)
    {
        planar_ = planar;
    }
    /// Why GL could not be used (empty when fine).
    const QString &glError() const
    {
        return glError_;
    }
    /// GL_RENDERER / GL_VERSION once initialised.
    QString glDescription() const;

signals:
    /// A click (no drag) landed on primitive @p name (empty: on nothing).
    void primitiveClicked(const QString &name);
    /// A Ctrl-drag moved to @p position; @p finished on release (one undo step per drag).
    void dragMoved(const Eigen::Vector3d &position, bool finished);
    void glFailed(const QString &message);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;

private:
    enum class Mode
    {
        None,
        Orbit,
        Pan,
        Drag
    };
    void releaseGl();
    void orbit(double dxPx, double dyPx);
    void pan(double dxPx, double dyPx);
    void zoom(double steps);
    void updateClipping();
    std::optional<Eigen::Vector3d> dragPoint(const QPointF &pos) const;

    render::Renderer renderer_;
    render::Scene scene_;
    render::Camera camera_;
    bool fitPending_ = true;
    QString glError_;
    Mode mode_ = Mode::None;
    QPointF pressPos_;
    QPointF lastPos_;
    bool moved_ = false;
    DragPlane dragPlane_ = DragPlane::Horizontal;
    std::optional<Eigen::Vector3d> anchor_;
    Eigen::Vector3d dragStart_ = Eigen::Vector3d::Zero();  ///< world point under the cursor at press
    Eigen::Vector3d anchorStart_ = Eigen::Vector3d::Zero();
    bool planar_ = false;
    Framing framing_;
};

}  // namespace pathlab::gui
