#pragma once
/// @file
/// The property editor: what is selected in the scene tree, as fields. Obstacles get name, size, position and
/// orientation; start and goal get joint sliders with live collision feedback and a tool target solved with
/// IK; Bézier control points get their coordinates. Every change goes through SceneDocument (undoable).

#include <vector>

#include <QtWidgets/QWidget>

#include "SceneDocument.h"

QT_FORWARD_DECLARE_CLASS(QStackedWidget)
QT_FORWARD_DECLARE_CLASS(QLabel)
QT_FORWARD_DECLARE_CLASS(QLineEdit)
QT_FORWARD_DECLARE_CLASS(QDoubleSpinBox)
QT_FORWARD_DECLARE_CLASS(QSlider)
QT_FORWARD_DECLARE_CLASS(QVBoxLayout)
QT_FORWARD_DECLARE_CLASS(QGroupBox)
QT_FORWARD_DECLARE_CLASS(QFormLayout)

namespace pathlab::gui
{

class PropertyPanel : public QWidget
{
    Q_OBJECT
public:
    explicit PropertyPanel(SceneDocument *document, QWidget *parent = nullptr);

    void setSelection(const Selection &selection);
    const Selection &selection() const
    {
        return selection_;
    }
    /// The joint sliders of the shown endpoint, in joint order (empty unless start or goal is selected).
    const std::vector<QSlider *> &jointSliders() const
    {
        return sliders_;
    }
    /// The collision feedback line under the sliders.
    QString collisionText() const;

public slots:
    /// Re-reads every field from the document (after an edit, undo or redo).
    void refresh();

private:
    QWidget *buildObstaclePage();
    QWidget *buildEndpointPage();
    QWidget *buildPointPage();
    QWidget *buildRobotPage();
    void rebuildSliders();
    void commitObstacle(int field);
    void commitSliders();
    void commitToolTarget();
    void commitJointValue(std::size_t joint);
    void refreshRobotPage();
    void refreshObstaclePage();
    void refreshEndpointPage();
    void refreshPointPage();
    void commitControlPoint();
    QDoubleSpinBox *lengthSpin();

    SceneDocument *document_;
    Selection selection_;
    bool updating_ = false;
    int mergeSession_ = 1;  ///< one undo step per slider drag or spin-box edit session

    QStackedWidget *pages_ = nullptr;
    QLabel *emptyHint_ = nullptr;
    // Robot page.
    QLineEdit *sceneName_ = nullptr;
    QLabel *robotInfo_ = nullptr;
    // Obstacle page.
    QFormLayout *obstacleForm_ = nullptr;
    QLineEdit *obstacleName_ = nullptr;
    QLabel *obstacleShape_ = nullptr;
    QDoubleSpinBox *size_[3] = {};
    QLabel *sizeLabel_[3] = {};
    QDoubleSpinBox *position_[3] = {};
    QDoubleSpinBox *rpy_[3] = {};
    // Endpoint page.
    QGroupBox *jointsBox_ = nullptr;
    QVBoxLayout *slidersLayout_ = nullptr;
    std::vector<QSlider *> sliders_;
    std::vector<QDoubleSpinBox *> sliderLabels_;  ///< the typed value beside each slider
    QLabel *collision_ = nullptr;
    QDoubleSpinBox *tool_[3] = {};
    QLabel *ikStatus_ = nullptr;
    // Control point page.
    QDoubleSpinBox *point_[3] = {};
    QLabel *pointTitle_ = nullptr;
};

}  // namespace pathlab::gui
