#include "PropertyPanel.h"

#include <cmath>

#include <QtWidgets/QDoubleSpinBox>
#include <QtWidgets/QFormLayout>
#include <QtWidgets/QGroupBox>
#include <QtWidgets/QHBoxLayout>
#include <QtWidgets/QLabel>
#include <QtWidgets/QLineEdit>
#include <QtWidgets/QPushButton>
#include <QtWidgets/QSlider>
#include <QtWidgets/QStackedWidget>
#include <QtWidgets/QVBoxLayout>

#include "Units.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/core/Units.h"

namespace pathlab::gui
{

namespace
{

constexpr int kSliderSteps = 2000;
// The panel shows every angle in degrees, whatever the scene file uses.
constexpr double kDeg = core::kDegreesPerRadian;

enum Page
{
    kEmpty,
    kRobot,
    kObstacle,
    kEndpoint,
    kPoint
};

QLabel *hint(const QString &text)
{
    auto *label = new QLabel(text);
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: #666;"));
    return label;
}

}  // namespace

PropertyPanel::PropertyPanel(SceneDocument *document, QWidget *parent) : QWidget(parent), document_(document)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    pages_ = new QStackedWidget(this);
    layout->addWidget(pages_);
    emptyHint_ = hint(tr("Select an item in the scene tree, or click an obstacle in the view, to edit it here."));
    emptyHint_->setAlignment(Qt::AlignTop);
    pages_->addWidget(emptyHint_);
    pages_->addWidget(buildRobotPage());
    pages_->addWidget(buildObstaclePage());
    pages_->addWidget(buildEndpointPage());
    pages_->addWidget(buildPointPage());
    connect(document_, &SceneDocument::sceneChanged, this, &PropertyPanel::refresh);
}

QDoubleSpinBox *PropertyPanel::lengthSpin()
{
    auto *spin = new QDoubleSpinBox(this);
    spin->setRange(-1e4, 1e4);
    spin->setDecimals(2);
    spin->setKeyboardTracking(false);
    return spin;
}

QWidget *PropertyPanel::buildRobotPage()
{
    auto *page = new QWidget(this);
    auto *form = new QFormLayout(page);
    sceneName_ = new QLineEdit(page);
    sceneName_->setObjectName(QStringLiteral("sceneName"));
    connect(sceneName_, &QLineEdit::editingFinished, this,
            [this]()
            {
                if (!updating_ && sceneName_->text().toStdString() != document_->scene().name)
                    document_->setSceneName(sceneName_->text().toStdString());
            });
    form->addRow(tr("Scene name"), sceneName_);
    robotInfo_ = new QLabel(page);
    robotInfo_->setWordWrap(true);
    robotInfo_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(robotInfo_);
    return page;
}

QWidget *PropertyPanel::buildObstaclePage()
{
    auto *page = new QWidget(this);
    auto *form = new QFormLayout(page);
    obstacleForm_ = form;
    obstacleName_ = new QLineEdit(page);
    obstacleName_->setObjectName(QStringLiteral("obstacleName"));
    connect(obstacleName_, &QLineEdit::editingFinished, this, [this]() { commitObstacle(0); });
    form->addRow(tr("Name"), obstacleName_);
    obstacleShape_ = new QLabel(page);
    form->addRow(tr("Shape"), obstacleShape_);
    const char *axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
    {
        size_[i] = lengthSpin();
        size_[i]->setRange(0.001, 1e4);
        size_[i]->setObjectName(QStringLiteral("size%1").arg(i));
        sizeLabel_[i] = new QLabel(page);
        connect(size_[i], &QDoubleSpinBox::valueChanged, this, [this, i]() { commitObstacle(1 + i); });
        form->addRow(sizeLabel_[i], size_[i]);
    }
    for (int i = 0; i < 3; ++i)
    {
        position_[i] = lengthSpin();
        position_[i]->setObjectName(QStringLiteral("position%1").arg(i));
        connect(position_[i], &QDoubleSpinBox::valueChanged, this, [this, i]() { commitObstacle(4 + i); });
        form->addRow(tr("Position %1").arg(QLatin1String(axes[i])), position_[i]);
    }
    const char *angles[3] = {"Roll", "Pitch", "Yaw"};
    for (int i = 0; i < 3; ++i)
    {
        rpy_[i] = new QDoubleSpinBox(page);
        rpy_[i]->setObjectName(QStringLiteral("rpy%1").arg(i));
        rpy_[i]->setRange(-180.0, 180.0);
        rpy_[i]->setDecimals(1);
        rpy_[i]->setSuffix(QStringLiteral(" °"));
        rpy_[i]->setKeyboardTracking(false);
        connect(rpy_[i], &QDoubleSpinBox::valueChanged, this, [this, i]() { commitObstacle(7 + i); });
        form->addRow(tr(angles[i]), rpy_[i]);
    }
    form->addRow(
        hint(tr("Ctrl+drag in the view moves the obstacle on the horizontal plane; Ctrl+Shift+drag "
                "moves it up and down.")));
    return page;
}

QWidget *PropertyPanel::buildEndpointPage()
{
    auto *page = new QWidget(this);
    auto *layout = new QVBoxLayout(page);
    layout->setContentsMargins(0, 0, 0, 0);
    jointsBox_ = new QGroupBox(tr("Joints"), page);
    slidersLayout_ = new QVBoxLayout(jointsBox_);
    layout->addWidget(jointsBox_);
    collision_ = new QLabel(page);
    collision_->setObjectName(QStringLiteral("collisionStatus"));
    collision_->setWordWrap(true);
    layout->addWidget(collision_);
    auto *toolBox = new QGroupBox(tr("Tool target (inverse kinematics)"), page);
    auto *form = new QFormLayout(toolBox);
    const char *axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
    {
        tool_[i] = lengthSpin();
        tool_[i]->setObjectName(QStringLiteral("tool%1").arg(i));
        connect(tool_[i], &QDoubleSpinBox::valueChanged, this, [this]() { commitToolTarget(); });
        form->addRow(tr("Tool %1").arg(QLatin1String(axes[i])), tool_[i]);
    }
    ikStatus_ = new QLabel(toolBox);
    ikStatus_->setObjectName(QStringLiteral("ikStatus"));
    ikStatus_->setWordWrap(true);
    form->addRow(ikStatus_);
    form->addRow(hint(tr("Ctrl+drag in the view moves the tool target; the arm follows by inverse kinematics.")));
    layout->addWidget(toolBox);
    layout->addStretch(1);
    return page;
}

QWidget *PropertyPanel::buildPointPage()
{
    auto *page = new QWidget(this);
    auto *form = new QFormLayout(page);
    pointTitle_ = new QLabel(page);
    form->addRow(pointTitle_);
    const char *axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
    {
        point_[i] = lengthSpin();
        point_[i]->setObjectName(QStringLiteral("point%1").arg(i));
        connect(point_[i], &QDoubleSpinBox::valueChanged, this, [this]() { commitControlPoint(); });
        form->addRow(QLatin1String(axes[i]), point_[i]);
    }
    auto *buttons = new QHBoxLayout;
    auto *add = new QPushButton(tr("Add point"), page);
    auto *remove = new QPushButton(tr("Delete point"), page);
    connect(add, &QPushButton::clicked, this,
            [this]() {
                setSelection({Selection::Kind::ControlPoint, document_->addControlPoint()});
            });
    connect(remove, &QPushButton::clicked, this,
            [this]()
            {
                document_->removeControlPoint(selection_.index);
                setSelection({});
            });
    buttons->addWidget(add);
    buttons->addWidget(remove);
    form->addRow(buttons);
    form->addRow(hint(tr("Ctrl+drag in the view moves the control point.")));
    return page;
}

void PropertyPanel::setSelection(const Selection &selection)
{
    selection_ = selection;
    refresh();
}

QString PropertyPanel::collisionText() const
{
    return collision_->text();
}

void PropertyPanel::rebuildSliders()
{
    for (QSlider *s : sliders_)
        delete s->parentWidget();
    sliders_.clear();
    sliderLabels_.clear();
    const auto problem = document_->problem();
    if (!problem)
        return;
    for (std::size_t j = 0; j < problem->robot().dof(); ++j)
    {
        const core::JointInfo &info = problem->robot().joints()[j];
        auto *row = new QWidget(jointsBox_);
        auto *h = new QHBoxLayout(row);
        h->setContentsMargins(0, 0, 0, 0);
        auto *name = new QLabel(QString::fromStdString(info.name), row);
        name->setMinimumWidth(60);
        auto *slider = new QSlider(Qt::Horizontal, row);
        slider->setObjectName(QStringLiteral("joint%1").arg(j));
        slider->setRange(0, kSliderSteps);
        slider->setMinimumWidth(60);
        // The value typed beside its slider (degrees; point robots: the scene's length unit).
        auto *value = new QDoubleSpinBox(row);
        value->setObjectName(QStringLiteral("jointValue%1").arg(j));
        value->setKeyboardTracking(false);
        value->setDecimals(problem->pointRobot() ? 2 : 1);
        const double scale = problem->pointRobot() ? lengthScale(document_->scene()) : kDeg;
        value->setRange(info.lower * scale, info.upper * scale);
        value->setSuffix(problem->pointRobot() ? QStringLiteral(" ") + lengthUnitName(document_->scene()) :
                                                 QStringLiteral(" °"));
        h->addWidget(name);
        h->addWidget(slider, 1);
        h->addWidget(value);
        slidersLayout_->addWidget(row);
        sliders_.push_back(slider);
        sliderLabels_.push_back(value);
        connect(slider, &QSlider::valueChanged, this, [this]() { commitSliders(); });
        connect(slider, &QSlider::sliderReleased, this, [this]() { ++mergeSession_; });
        connect(value, &QDoubleSpinBox::valueChanged, this, [this, j]() { commitJointValue(j); });
    }
}

void PropertyPanel::refresh()
{
    updating_ = true;
    switch (selection_.kind)
    {
        case Selection::Kind::None:
            pages_->setCurrentIndex(kEmpty);
            break;
        case Selection::Kind::Robot:
            refreshRobotPage();
            break;
        case Selection::Kind::Obstacle:
            refreshObstaclePage();
            break;
        case Selection::Kind::Start:
        case Selection::Kind::Goal:
            refreshEndpointPage();
            break;
        case Selection::Kind::ControlPoint:
            refreshPointPage();
            break;
    }
    updating_ = false;
}

void PropertyPanel::refreshRobotPage()
{
    const core::Scene &scene = document_->scene();
    const double scale = lengthScale(scene);
    const QString unit = QStringLiteral(" ") + lengthUnitName(scene);
    const auto problem = document_->problem();
    pages_->setCurrentIndex(kRobot);
    sceneName_->setText(QString::fromStdString(scene.name));
    QString info;
    if (const auto *urdf = scene.urdfRobot())
        info = tr("URDF robot: %1\nTool link: %2")
                   .arg(QString::fromStdString(urdf->urdf), QString::fromStdString(urdf->toolLink));
    else if (const auto *p = scene.pointRobot())
        info = tr("Point robot in %1-D, radius %2%3").arg(p->dimension).arg(p->radius * scale).arg(unit);
    if (problem)
    {
        info += tr("\n%1 joints:").arg(problem->robot().dof());
        for (const auto &j : problem->robot().joints())
            info += QStringLiteral("\n  %1  [%2, %3]")
                        .arg(QString::fromStdString(j.name))
                        .arg(problem->pointRobot() ? j.lower * scale : j.lower * kDeg, 0, 'f', 1)
                        .arg(problem->pointRobot() ? j.upper * scale : j.upper * kDeg, 0, 'f', 1);
    }
    if (!document_->problemError().isEmpty())
        info += tr("\n\nThe scene cannot be planned: %1").arg(document_->problemError());
    robotInfo_->setText(info);
}

void PropertyPanel::refreshObstaclePage()
{
    const core::Scene &scene = document_->scene();
    const double scale = lengthScale(scene);
    const QString unit = QStringLiteral(" ") + lengthUnitName(scene);
    if (selection_.index < 0 || selection_.index >= static_cast<int>(scene.obstacles.size()))
    {
        selection_ = {};
        pages_->setCurrentIndex(kEmpty);
        return;
    }
    pages_->setCurrentIndex(kObstacle);
    const core::SceneObstacle &o = scene.obstacles[static_cast<std::size_t>(selection_.index)];
    obstacleName_->setText(QString::fromStdString(o.name));
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    QString labels[3];
    int shown = 0;
    if (const auto *box = std::get_if<core::BoxShape>(&o.geometry))
    {
        obstacleShape_->setText(tr("Box"));
        size = box->size;
        labels[0] = tr("Size x");
        labels[1] = tr("Size y");
        labels[2] = tr("Size z");
        shown = 3;
    }
    else if (const auto *s = std::get_if<core::SphereShape>(&o.geometry))
    {
        obstacleShape_->setText(tr("Sphere"));
        size.x() = s->radius;
        labels[0] = tr("Radius");
        shown = 1;
    }
    else if (const auto *c = std::get_if<core::CylinderShape>(&o.geometry))
    {
        obstacleShape_->setText(tr("Cylinder (axis along local z)"));
        size = Eigen::Vector3d(c->radius, c->length, 0.0);
        labels[0] = tr("Radius");
        labels[1] = tr("Length");
        shown = 2;
    }
    else
    {
        const auto &w = std::get<core::WallShape>(o.geometry);
        obstacleShape_->setText(tr("Wall (%1, %2) to (%3, %4)")
                                    .arg(w.from.x() * scale)
                                    .arg(w.from.y() * scale)
                                    .arg(w.to.x() * scale)
                                    .arg(w.to.y() * scale));
        size = Eigen::Vector3d(w.thickness, w.height, 0.0);
        labels[0] = tr("Thickness");
        labels[1] = tr("Height");
        shown = scene.planar() ? 1 : 2;
    }
    // A sphere looks the same however it is turned: no roll, pitch and yaw to edit.
    const bool turnable = !std::holds_alternative<core::SphereShape>(o.geometry);
    for (int i = 0; i < 3; ++i)
    {
        obstacleForm_->setRowVisible(size_[i], i < shown);
        obstacleForm_->setRowVisible(rpy_[i], turnable);
        sizeLabel_[i]->setText(labels[i]);
        size_[i]->setSuffix(unit);
        size_[i]->setValue(size[i] * scale);
        position_[i]->setSuffix(unit);
        position_[i]->setValue(o.position[i] * scale);
        position_[i]->setEnabled(!(scene.planar() && i == 2));
        rpy_[i]->setValue(o.rpy[i] * kDeg);
    }
}

void PropertyPanel::refreshEndpointPage()
{
    const core::Scene &scene = document_->scene();
    const double scale = lengthScale(scene);
    const QString unit = QStringLiteral(" ") + lengthUnitName(scene);
    const auto problem = document_->problem();
    pages_->setCurrentIndex(kEndpoint);
    const Endpoint endpoint = selection_.kind == Selection::Kind::Start ? Endpoint::Start : Endpoint::Goal;
    jointsBox_->setTitle(endpoint == Endpoint::Start ? tr("Start joints") : tr("Goal joints"));
    ikStatus_->clear();  // a refused tool target is news only until the next change
    if (!problem)
        return;
    if (sliders_.size() != problem->robot().dof())
        rebuildSliders();
    const std::vector<double> q = document_->endpointJoints(endpoint);
    for (std::size_t j = 0; j < sliders_.size() && j < q.size(); ++j)
    {
        const core::JointInfo &info = problem->robot().joints()[j];
        const double t = (q[j] - info.lower) / std::max(info.upper - info.lower, 1e-12);
        sliders_[j]->setValue(static_cast<int>(std::lround(t * kSliderSteps)));
        sliderLabels_[j]->setValue(q[j] * (problem->pointRobot() ? scale : kDeg));
    }
    const core::CollisionReport report = document_->checkConfiguration(q);
    if (q.empty())
        collision_->setText(QString());
    else if (report.collision)
        collision_->setText(QStringLiteral("<span style='color:#c62828'><b>In collision:</b> %1</span>")
                                .arg(QString::fromStdString(report.describe()).toHtmlEscaped()));
    else
        collision_->setText(QStringLiteral("<span style='color:#2e7d32'><b>Collision-free</b></span>"));
    if (!q.empty())
    {
        const Eigen::Vector3d tool = problem->toolPoint(q.data());
        for (int i = 0; i < 3; ++i)
        {
            tool_[i]->setSuffix(unit);
            tool_[i]->setValue(tool[i] * scale);
            tool_[i]->setEnabled(!(scene.planar() && i == 2));
        }
    }
}

void PropertyPanel::refreshPointPage()
{
    const core::Scene &scene = document_->scene();
    const double scale = lengthScale(scene);
    const QString unit = QStringLiteral(" ") + lengthUnitName(scene);
    if (!scene.bezier || selection_.index < 0 ||
        selection_.index >= static_cast<int>(scene.bezier->controlPoints.size()))
    {
        selection_ = {};
        pages_->setCurrentIndex(kEmpty);
        return;
    }
    pages_->setCurrentIndex(kPoint);
    pointTitle_->setText(tr("<b>Bézier control point P%1</b>").arg(selection_.index));
    const Eigen::Vector3d &p = scene.bezier->controlPoints[static_cast<std::size_t>(selection_.index)];
    for (int i = 0; i < 3; ++i)
    {
        point_[i]->setSuffix(unit);
        point_[i]->setValue(p[i] * scale);
    }
}

void PropertyPanel::commitObstacle(int field)
{
    if (updating_ || selection_.kind != Selection::Kind::Obstacle)
        return;
    const core::Scene &scene = document_->scene();
    if (selection_.index < 0 || selection_.index >= static_cast<int>(scene.obstacles.size()))
        return;
    const double scale = lengthScale(scene);
    core::SceneObstacle o = scene.obstacles[static_cast<std::size_t>(selection_.index)];
    if (field == 0)
    {
        const std::string name = obstacleName_->text().trimmed().toStdString();
        if (name.empty() || name == o.name)
            return;
        for (const auto &other : scene.obstacles)
            if (other.name == name)
            {
                // Names are unique in a scene: put the old one back and say why.
                obstacleName_->setText(QString::fromStdString(o.name));
                obstacleName_->setToolTip(tr("'%1' is taken by another obstacle").arg(QString::fromStdString(name)));
                return;
            }
        o.name = name;
    }
    else if (field <= 3)
    {
        const double v = size_[field - 1]->value() / scale;
        if (auto *box = std::get_if<core::BoxShape>(&o.geometry))
            box->size[field - 1] = v;
        else if (auto *s = std::get_if<core::SphereShape>(&o.geometry))
            s->radius = v;
        else if (auto *c = std::get_if<core::CylinderShape>(&o.geometry))
            (field == 1 ? c->radius : c->length) = v;
        else if (auto *w = std::get_if<core::WallShape>(&o.geometry))
            (field == 1 ? w->thickness : w->height) = v;
    }
    else if (field <= 6)
        o.position[field - 4] = position_[field - 4]->value() / scale;
    else
        // Divided by kDeg as always, not core::angleToSi() (times kRadiansPerDegree): the two round apart for
        // about one spin-box value in eight, and an edit stores the radians it stored before.
        o.rpy[field - 7] = rpy_[field - 7]->value() / kDeg;
    // Consecutive changes of one field of one obstacle are one undo step.
    document_->setObstacle(selection_.index, o, 1000 + selection_.index * 16 + field);
}

void PropertyPanel::commitSliders()
{
    if (updating_ || (selection_.kind != Selection::Kind::Start && selection_.kind != Selection::Kind::Goal))
        return;
    const auto problem = document_->problem();
    if (!problem)
        return;
    std::vector<double> q(sliders_.size());
    for (std::size_t j = 0; j < q.size(); ++j)
    {
        const core::JointInfo &info = problem->robot().joints()[j];
        q[j] = info.lower + (info.upper - info.lower) * sliders_[j]->value() / kSliderSteps;
    }
    const Endpoint endpoint = selection_.kind == Selection::Kind::Start ? Endpoint::Start : Endpoint::Goal;
    document_->setEndpointJoints(endpoint, q, 100000 + mergeSession_ * 2 + (endpoint == Endpoint::Goal ? 1 : 0));
}

void PropertyPanel::commitToolTarget()
{
    if (updating_ || (selection_.kind != Selection::Kind::Start && selection_.kind != Selection::Kind::Goal))
        return;
    const double scale = lengthScale(document_->scene());
    const Eigen::Vector3d p(tool_[0]->value() / scale, tool_[1]->value() / scale, tool_[2]->value() / scale);
    const Endpoint endpoint = selection_.kind == Selection::Kind::Start ? Endpoint::Start : Endpoint::Goal;
    if (document_->setEndpointTool(endpoint, p))
        return;
    // Refused: the fields go back to the endpoint that is, and the message says what was refused.
    const QString unit = lengthUnitName(document_->scene());
    refresh();
    ikStatus_->setText(tr("<span style='color:#c62828'>(%1, %2, %3) %4 is out of reach: no joint configuration "
                          "within the limits reaches it.</span>")
                           .arg(p.x() * scale, 0, 'g', 6)
                           .arg(p.y() * scale, 0, 'g', 6)
                           .arg(p.z() * scale, 0, 'g', 6)
                           .arg(unit));
}

void PropertyPanel::commitJointValue(std::size_t joint)
{
    if (updating_ || joint >= sliders_.size() ||
        (selection_.kind != Selection::Kind::Start && selection_.kind != Selection::Kind::Goal))
        return;
    const auto problem = document_->problem();
    if (!problem)
        return;
    const Endpoint endpoint = selection_.kind == Selection::Kind::Start ? Endpoint::Start : Endpoint::Goal;
    std::vector<double> q = document_->endpointJoints(endpoint);
    if (q.size() != sliders_.size())
        return;
    q[joint] = sliderLabels_[joint]->value() / (problem->pointRobot() ? lengthScale(document_->scene()) : kDeg);
    document_->setEndpointJoints(endpoint, q, 100000 + mergeSession_ * 2 + (endpoint == Endpoint::Goal ? 1 : 0));
    ++mergeSession_;  // each typed value is its own undo step
}

void PropertyPanel::commitControlPoint()
{
    if (updating_ || selection_.kind != Selection::Kind::ControlPoint)
        return;
    const double scale = lengthScale(document_->scene());
    const Eigen::Vector3d p(point_[0]->value() / scale, point_[1]->value() / scale, point_[2]->value() / scale);
    document_->setControlPoint(selection_.index, p, 2000 + selection_.index);
}

}  // namespace pathlab::gui
