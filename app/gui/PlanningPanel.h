#pragma once
/// @file
/// The Planning dock: planner choice (every registered planner), its generated parameter editor, time limit and
/// seed, Plan/Cancel (planning runs in a worker thread), the result's status and metrics, and an animation of
/// the arm along the path (play, pause, scrub, speed).

#include <optional>
#include <vector>

#include <QtWidgets/QWidget>

#include "SceneDocument.h"
#include "Workers.h"

QT_FORWARD_DECLARE_CLASS(QComboBox)
QT_FORWARD_DECLARE_CLASS(QDoubleSpinBox)
QT_FORWARD_DECLARE_CLASS(QSpinBox)
QT_FORWARD_DECLARE_CLASS(QCheckBox)
QT_FORWARD_DECLARE_CLASS(QPushButton)
QT_FORWARD_DECLARE_CLASS(QToolButton)
QT_FORWARD_DECLARE_CLASS(QLabel)
QT_FORWARD_DECLARE_CLASS(QSlider)
QT_FORWARD_DECLARE_CLASS(QTimer)
QT_FORWARD_DECLARE_CLASS(QFormLayout)

namespace pathlab::gui
{

class ParamEditor;

class PlanningPanel : public QWidget
{
    Q_OBJECT
public:
    explicit PlanningPanel(SceneDocument *document, QWidget *parent = nullptr);

    PlanController *controller()
    {
        return controller_;
    }
    /// Selects a planner by registry name; false when there is none of that name.
    bool setPlanner(const QString &name);
    QString planner() const;
    ParamEditor *paramEditor()
    {
        return params_;
    }
    void setTimeLimit(double seconds);
    double timeLimit() const;
    /// The request Plan would send.
    core::PlanRequest request() const;
    /// The configuration the animation shows (unset: no path, or at rest at the start).
    std::optional<std::vector<double>> animatedConfiguration() const;
    bool showPlannerGraph() const;
    QString statusText() const;
    QSlider *scrubber()
    {
        return scrub_;
    }
    void setAnimationPlaying(bool playing);
    bool animationPlaying() const;

public slots:
    void plan();
    void cancel();

signals:
    /// The path, the animation frame or the graph option changed: the view should be redrawn.
    void displayChanged();

private:
    void onPlannerChanged();
    void onPlanningFinished();
    void onPlanResultChanged();
    void updateButtons();
    void advanceAnimation();

    SceneDocument *document_;
    PlanController *controller_;
    QComboBox *plannerCombo_ = nullptr;
    QLabel *plannerInfo_ = nullptr;
    ParamEditor *params_ = nullptr;
    QDoubleSpinBox *timeLimit_ = nullptr;
    QSpinBox *seed_ = nullptr;
    QCheckBox *simplify_ = nullptr;
    QCheckBox *graph_ = nullptr;
    QPushButton *planButton_ = nullptr;
    QPushButton *cancelButton_ = nullptr;
    QLabel *status_ = nullptr;
    QFormLayout *metricsForm_ = nullptr;
    QLabel *metrics_ = nullptr;
    QToolButton *play_ = nullptr;
    QSlider *scrub_ = nullptr;
    QComboBox *speed_ = nullptr;
    QLabel *timeLabel_ = nullptr;
    QTimer *timer_ = nullptr;
    unsigned long planRevision_ = 0;  ///< the document revision the running plan was started on
    double duration_ = 2.0;           ///< s of animation at 1x: the path's traversal time when known
    std::vector<std::vector<double>> densePath_;
    std::vector<double> arcLength_;  ///< cumulative, joint space, parallel to densePath_
};

}  // namespace pathlab::gui
