#include "pathlab/core/Problem.h"
#include "pathlab/core/PlannerRegistry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Kinematics.h"
#include "pathlab/core/PlanningGroup.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/core/ToolKinematics5250.h"
#include "pathlab/core/ToolPoseGoal.h"
#include "pathlab/core/Units.h"
#include "pathlab/planners/SolveOutcome.h"
#include "ToolTargets.h"

namespace pathlab::core
{

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{

double angleOut(const Scene &scene, double radians)
{
    return scene.units.angle == AngleUnit::Degree ? radians * 180.0 / M_PI : radians;
}

std::string angleUnit(const Scene &scene)
{
    return scene.units.angle == AngleUnit::Degree ? "deg" : "rad";
}

std::string number(double x)
{
    std::ostringstream out;
    out.precision(6);
    out << x;
    return out.str();
}

// Identity kinematics: a point robot's state is its tool point.
class PointToolKinematics : public planners::ToolKinematics
{
public:
    PointToolKinematics(unsigned int dimension, JointStateLayout layout)
      : dimension_(dimension), layout_(std::move(layout))
    {
    }
    unsigned int workspaceDimension() const override
    {
        return dimension_;
    }
    Eigen::Vector3d forward(const ob::State *state) const override
    {
        const JointValues v(layout_, state);
        return {v[0], v[1], dimension_ == 3 ? v[2] : 0.0};
    }
    bool inverse(const Eigen::Vector3d &point, const ob::State *, ob::State *result) const override
    {
        layout_.write(point.data(), result);
        return true;
    }

private:
    unsigned int dimension_;
    JointStateLayout layout_;
};

// Tool-point kinematics of a URDF arm that is not 5250-shaped: damped least squares from the seed.
class NumericalToolKinematics : public planners::ToolKinematics
{
public:
    explicit NumericalToolKinematics(std::shared_ptr<const RobotModel> robot)
      : ik_(robot), robot_(std::move(robot)), layout_(JointStateLayout::of(*robot_))
    {
    }
    unsigned int workspaceDimension() const override
    {
        return 3;
    }
    Eigen::Vector3d forward(const ob::State *state) const override
    {
        return robot_->toolPosition(JointValues(layout_, state).data());
    }
    bool inverse(const Eigen::Vector3d &point, const ob::State *seed, ob::State *result) const override
    {
        const std::size_t n = robot_->dof();
        Eigen::VectorXd start = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
        if (seed)
            start = Eigen::Map<const Eigen::VectorXd>(JointValues(layout_, seed).data(), static_cast<Eigen::Index>(n));
        NumericalIkResult r = ik_.solvePosition(point, start);
        if (!r.converged)
            return false;
        layout_.write(r.q.data(), result);
        return true;
    }

private:
    NumericalIk ik_;
    std::shared_ptr<const RobotModel> robot_;
    JointStateLayout layout_;
};

planners::ToolKinematicsPtr makeToolKinematics(const std::shared_ptr<const RobotModel> &robot)
{
    if (detail::is5250Shaped(*robot))
        return std::make_shared<LabVolt5250ToolKinematics>(robot);
    return std::make_shared<NumericalToolKinematics>(robot);
}

}  // namespace

std::string pointRobotUrdf(int dimension, const Eigen::Vector3d &min, const Eigen::Vector3d &max, double radius)
{
    // A true point is a sphere too small to matter at any scene scale (FCL needs a positive radius).
    const double r = radius > 0.0 ? radius : 1e-9;
    const char *axes[3] = {"1 0 0", "0 1 0", "0 0 1"};
    const char *names[3] = {"x", "y", "z"};
    std::ostringstream urdf;
    urdf.precision(17);
    urdf << "<?xml version=\"1.0\"?>\n<robot name=\"point" << dimension << "d\">\n  <link name=\"world\"/>\n";
    std::string parent = "world";
    for (int i = 0; i < dimension; ++i)
    {
        std::string child = i + 1 == dimension ? "point" : std::string("slide_") + names[i];
        urdf << "  <link name=\"" << child << "\">";
        if (i + 1 == dimension)
            urdf << "\n    <collision><geometry><sphere radius=\"" << r << "\"/></geometry></collision>\n"
                 << "    <visual><geometry><sphere radius=\"" << r << "\"/></geometry></visual>\n  ";
        urdf << "</link>\n";
        urdf << "  <joint name=\"" << names[i] << "\" type=\"prismatic\">\n"
             << "    <parent link=\"" << parent << "\"/><child link=\"" << child << "\"/>\n"
             << "    <axis xyz=\"" << axes[i] << "\"/>\n"
             << "    <limit lower=\"" << min[i] << "\" upper=\"" << max[i] << "\" velocity=\"1\" effort=\"1\"/>\n"
             << "  </joint>\n";
        parent = child;
    }
    urdf << "</robot>\n";
    return urdf.str();
}

PlanningProblem PlanningProblem::load(const std::filesystem::path &sceneFile)
{
    return fromScene(loadScene(sceneFile));
}

// Over the 120-line rule: robot, collision, OMPL space and the endpoint resolver (a lambda over all three) in one
// pass; splitting along those seams is still to do (issue 15).
PlanningProblem PlanningProblem::fromScene(const Scene &sceneIn)
{
    PlanningProblem p;
    auto scene = std::make_shared<Scene>(sceneIn);
    p.scene_ = scene;
    // A scene names a planner only by registry name (never a library): an unknown one is an error here, not
    // a silent fall-back when someone plans with the scene's settings.
    if (scene->planning.planner && !PlannerRegistry::global().find(*scene->planning.planner))
        throw Error(
            sceneLocation(*scene, {}, "planning.planner",
                          "unknown planner '" + *scene->planning.planner + "' (run pathlab planners for the list)"));

    // Robot.
    if (const PointRobot *point = scene->pointRobot())
    {
        if (!scene->bounds)
            throw Error(sceneLocation(*scene, scene->robot.mark, "bounds", "a point robot needs bounds"));
        p.pointRobot_ = true;
        p.workspaceDimension_ = static_cast<unsigned int>(point->dimension);
        p.robot_ = std::make_shared<RobotModel>(RobotModel::loadUrdfString(
            pointRobotUrdf(point->dimension, scene->bounds->min, scene->bounds->max, point->radius), "point",
            scene->sourceName + " (point robot)"));
        p.toolKinematics_ =
            std::make_shared<PointToolKinematics>(p.workspaceDimension_, JointStateLayout::of(*p.robot_));
    }
    else
    {
        // URDF with meshes, SRDF and planning group (PlanningGroup.h): robot_ plans for the group's joints.
        SceneRobotModel loaded = loadSceneRobot(*scene, *scene->urdfRobot());
        p.robot_ = loaded.planning;
        p.fullRobot_ = loaded.full;
        p.group_ = std::move(loaded.group);
        if (loaded.srdf)
            p.srdf_ = std::make_shared<const SrdfModel>(std::move(*loaded.srdf));
        if (p.robot_->dof() == 0)
            throw Error(sceneLocation(*scene, scene->robot.mark, "robot.urdf",
                                      scene->urdfRobot()->urdfPath.string() + ": robot '" + p.robot_->name() +
                                          "' has no actuated joints (revolute, continuous or prismatic): nothing "
                                          "can move"));
        p.toolKinematics_ = makeToolKinematics(p.robot_);
    }
    if (!p.fullRobot_)
    {
        p.fullRobot_ = p.robot_;
        p.group_ = makePlanningGroup(*p.robot_, nullptr, "", {}, scene->sourceName);
    }

    // Collision.
    CollisionSettings collisionSettings;
    collisionSettings.padding = scene->planning.padding.value_or(0.0);
    // A point robot has one link: nothing to check against itself.
    collisionSettings.selfCollision = !p.pointRobot_;
    if (p.srdf_)
    {
        // MoveIt's rule: the SRDF's disabled pairs are the whole list (adjacent links stay disabled too).
        collisionSettings.sampleMatrix = false;
        for (const SrdfDisabledPair &pair : p.srdf_->disabledPairs)
            collisionSettings.disabledPairs.emplace_back(pair.link1, pair.link2);
    }
    p.collision_ = std::make_shared<CollisionChecker>(p.robot_, collisionObstacles(*scene), collisionSettings);

    // OMPL space and validity.
    auto space = makeJointStateSpace(*p.robot_);
    useSeededSamplers(*space);
    p.si_ = std::make_shared<ob::SpaceInformation>(space);
    p.validity_ = std::make_shared<FclStateValidityChecker>(p.si_, p.collision_);
    p.si_->setStateValidityChecker(p.validity_);
    if (scene->planning.motionResolution)
        p.motionFraction_ = *scene->planning.motionResolution;
    else if (p.pointRobot_)
        p.motionFraction_ = kDefaultPointMotionFraction;
    else  // at most half the extent: OMPL refuses fractions of 1 and above (a robot of tiny joint ranges)
        p.motionFraction_ = std::min(0.5, kDefaultArmMotionStep / space->getMaximumExtent());
    p.si_->setStateValidityCheckingResolution(p.motionFraction_);
    if (const PointRobot *point = scene->pointRobot())
        p.si_->setMotionValidator(std::make_shared<SweptSphereMotionValidator>(
            p.si_, p.validity_, point->radius > 0.0 ? point->radius : 1e-9));
    else
    {
        p.si_->setMotionValidator(std::make_shared<StoppableMotionValidator>(p.si_.get()));
        // Half a motion step: certified nodes one step apart vouch for the whole step between them. Coarse: two
        // steps, so coarse-certified nodes four steps apart vouch for the stretch between (on the arm scenes
        // 96-98 % of Bezier path states are coarse-certified, 83-89 % at four steps).
        const double step = p.motionFraction_ * space->getMaximumExtent();
        p.validity_->enableCertification(0.5 * step, 2.0 * step);
    }
    p.si_->setup();

    // Endpoints.
    auto resolve =
        [&](const std::optional<SceneTarget> &target, const char *field, std::vector<double> &q, EndpointStatus &status)
    {
        if (!target)
            throw Error(sceneLocation(*scene, {}, field, "missing: the scene needs a " + std::string(field)));
        const auto &joints = p.robot_->joints();
        std::vector<std::vector<double>> candidates;
        std::vector<std::string> notes;  // per candidate: how inverse kinematics found it
        if (const auto *state = std::get_if<NamedStateTarget>(&target->value))
        {
            if (!p.srdf_)
                throw Error(sceneLocation(*scene, target->mark, std::string(field) + ".state",
                                          "named states come from an SRDF; the robot has none (robot: {srdf: ...})"));
            try
            {
                candidates.push_back(groupStateValues(*p.fullRobot_, *p.srdf_, p.group_, state->name));
            }
            catch (const Error &e)
            {
                throw Error(sceneLocation(*scene, target->mark, std::string(field) + ".state", e.what()));
            }
        }
        else if (const auto *jt = std::get_if<JointTarget>(&target->value))
        {
            if (p.pointRobot_)
                throw Error(sceneLocation(*scene, target->mark, field,
                                          "a point robot's " + std::string(field) + " is a position, not joints"));
            if (jt->joints.size() != joints.size())
                throw Error(sceneLocation(*scene, target->mark, std::string(field) + ".joints",
                                          "expected " + std::to_string(joints.size()) + " joint values for robot '" +
                                              p.robot_->name() + "', got " + std::to_string(jt->joints.size())));
            for (std::size_t i = 0; i < joints.size(); ++i)
            {
                const JointInfo &j = joints[i];
                const double v = jt->joints[i];
                if (!j.continuous && (v < j.lower - 1e-9 || v > j.upper + 1e-9))
                    throw Error(
                        sceneLocation(*scene, target->mark, std::string(field) + ".joints[" + std::to_string(i) + "]",
                                      number(angleOut(*scene, v)) + " " + angleUnit(*scene) + " is outside joint '" +
                                          j.name + "' limits [" + number(angleOut(*scene, j.lower)) + ", " +
                                          number(angleOut(*scene, j.upper)) + "] " + angleUnit(*scene)));
            }
            candidates.push_back(jt->joints);
        }
        else if (const auto *pt = std::get_if<PointTarget>(&target->value))
        {
            if (!p.pointRobot_)
                throw Error(sceneLocation(*scene, target->mark, field,
                                          "an arm's " + std::string(field) + " needs joints or a tool target"));
            std::vector<double> v(joints.size());
            for (std::size_t i = 0; i < joints.size(); ++i)
            {
                v[i] = pt->position[static_cast<int>(i)];
                if (v[i] < joints[i].lower - 1e-12 || v[i] > joints[i].upper + 1e-12)
                    throw Error(sceneLocation(*scene, target->mark, std::string(field) + ".position",
                                              "outside the scene bounds"));
            }
            candidates.push_back(v);
        }
        else
        {
            const auto &tt = std::get<ToolTarget>(target->value);
            if (p.pointRobot_)
                throw Error(sceneLocation(*scene, target->mark, field,
                                          "a point robot's " + std::string(field) + " is a position"));
            // The goal's numerical IK starts from the start configuration: the solution nearest to it comes first.
            const bool goal = &q == &p.goal_;
            const std::vector<double> seed =
                goal && p.start_.size() == joints.size() ? p.start_ : std::vector<double>(joints.size(), 0.0);
            std::string why;
            detail::ToolTargetSolutions solved = detail::solveToolTarget(p.robot_, p.collision_, tt, seed, &why);
            if (solved.candidates.empty() && solved.ik.failure == ToolIkFailure::InCollision)
            {
                q = solved.ik.collidingSolution;
                status.valid = false;
                status.collision = p.collision_->check(q.data(), CollisionQuery{true, true});
                status.message = sceneLocation(*scene, target->mark, field,
                                               "in collision: " + status.collision.describe() + " (" + why + ")");
                status.ik = "numerical IK: " + why;
                return;
            }
            if (solved.candidates.empty())
                throw Error(sceneLocation(*scene, target->mark, std::string(field) + ".tool", why));
            candidates = std::move(solved.candidates);
            notes = std::move(solved.notes);
            if (goal && solved.numerical)
            {
                p.goalSolutions_ = candidates;
                p.goalIk_ = solved.solver;
                p.goalTarget_ = solved.target;
                p.goalRuns_ = solved.ik.attempts;
            }
        }
        // The first collision-free candidate wins; if all collide, report the first.
        for (std::size_t i = 0; i < candidates.size(); ++i)
        {
            const std::vector<double> &c = candidates[i];
            CollisionReport report = p.collision_->check(c.data(), CollisionQuery{true, true});
            if (!report.collision)
            {
                q = c;
                status = {true, {}, {}, i < notes.size() ? notes[i] : std::string()};
                return;
            }
            if (q.empty())
            {
                q = c;
                status.valid = false;
                status.collision = report;
                status.message = sceneLocation(*scene, target->mark, field, "in collision: " + report.describe());
                status.ik = i < notes.size() ? notes[i] : std::string();
            }
        }
        if (candidates.size() > 1)
            status.message += " (all " + std::to_string(candidates.size()) + " inverse-kinematics branches collide)";
    };
    resolve(scene->start, "start", p.start_, p.startStatus_);
    resolve(scene->goal, "goal", p.goal_, p.goalStatus_);
    if (p.goalSolutions_.empty() || !p.goalStatus_.valid)
        p.goalSolutions_ = {p.goal_};
    // Continuous joints as the state space holds them, in [-π, π) (forward kinematics is the same).
    std::vector<std::vector<double> *> configurations{&p.start_, &p.goal_};
    for (std::vector<double> &q : p.goalSolutions_)
        configurations.push_back(&q);
    for (std::vector<double> *q : configurations)
        for (std::size_t j = 0; j < q->size() && j < p.robot_->dof(); ++j)
            if (p.robot_->joints()[j].continuous)
                (*q)[j] = wrapAngle((*q)[j]);
    return p;
}

og::SimpleSetupPtr PlanningProblem::makeSetup() const
{
    auto setup = std::make_shared<og::SimpleSetup>(si_);
    ob::ScopedState<> start(si_->getStateSpace()), goal(si_->getStateSpace());
    jointLayout().write(start_.data(), start.get());
    jointLayout().write(goal_.data(), goal.get());
    setup->setStartAndGoalStates(start, goal);
    if (goalIk_)
        setup->setGoal(std::make_shared<ToolPoseGoal>(si_, goalIk_, goalTarget_, start_, goalSolutions_, goalRuns_));
    // Path length, stated: the optimizing planners would default to it anyway, some with a warning per run.
    setup->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si_));
    return setup;
}

void PlanningProblem::setGoalFor(og::SimpleSetup &setup, const ob::Planner &planner) const
{
    if (!goalIk_ || dynamic_cast<const planners::OutcomeReporter *>(&planner) == nullptr)
        return;
    auto states = std::make_shared<ob::GoalStates>(si_);
    ob::ScopedState<> s(si_->getStateSpace());
    for (const std::vector<double> &q : goalSolutions_)
    {
        jointLayout().write(q.data(), s.get());
        states->addState(s);
    }
    setup.setGoal(states);
}

Eigen::Vector3d PlanningProblem::toolPoint(const double *q) const
{
    return robot_->toolPosition(q);
}

double PlanningProblem::motionStep() const
{
    return motionFraction_ * si_->getStateSpace()->getMaximumExtent();
}

std::string PlanningProblem::lengthUnitName() const
{
    return core::lengthUnitName(scene_->units.length);
}

double PlanningProblem::toSceneLength(double metres) const
{
    return lengthFromSi(metres, scene_->units.length);
}

}  // namespace pathlab::core
