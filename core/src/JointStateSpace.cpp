#include "pathlab/core/JointStateSpace.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/tools/config/MagicConstants.h>

#include "pathlab/core/Error.h"

namespace pathlab::core
{

namespace ob = ompl::base;

namespace
{

constexpr double kTwoPi = 2.0 * M_PI;

/// OMPL 1.5.2's RealVectorIdentityProjectionEvaluator, the default projection of 1- and 2-D spaces, keeps
/// its copy size in bytes and projects that many doubles: KPIECE1, BKPIECE1, LBKPIECE1, SBL, ProjEST, PDST
/// abort in Eigen (or read past the state) on planar point-robot scenes. This is the same projection, right.
class IdentityProjection : public ob::ProjectionEvaluator
{
public:
    explicit IdentityProjection(const ob::StateSpace *space) : ob::ProjectionEvaluator(space) {}
    unsigned int getDimension() const override
    {
        return space_->getDimension();
    }
    void defaultCellSizes() override
    {
        bounds_ = space_->as<ob::RealVectorStateSpace>()->getBounds();
        cellSizes_.resize(getDimension());
        for (unsigned int i = 0; i < getDimension(); ++i)
            cellSizes_[i] = (bounds_.high[i] - bounds_.low[i]) / ompl::magic::PROJECTION_DIMENSION_SPLITS;
    }
    void project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
    {
        const double *values = state->as<ob::RealVectorStateSpace::StateType>()->values;
        for (unsigned int i = 0; i < getDimension(); ++i)
            projection[i] = values[i];
    }
};

/// The space of robots without continuous joints: exactly the real-vector space PathLab always had.
class RealJointStateSpace : public ob::RealVectorStateSpace
{
public:
    using ob::RealVectorStateSpace::RealVectorStateSpace;
    void registerProjections() override
    {
        if (getDimension() > 2)
            ob::RealVectorStateSpace::registerProjections();
        else if (getDimension() > 0)
            registerDefaultProjection(std::make_shared<IdentityProjection>(this));
    }
};

/// The joint values of a wrapped joint space, as OMPL projects real vectors: the identity up to two joints, a
/// random linear projection to max(2, ⌈ln n⌉) dimensions above. Cell sizes of the random one are inferred by
/// OMPL from samples (ProjectionEvaluator::setup()).
class JointValuesProjection : public ob::ProjectionEvaluator
{
public:
    explicit JointValuesProjection(const ob::StateSpace *space) : ob::ProjectionEvaluator(space), layout_(*space)
    {
        const auto n = static_cast<unsigned int>(layout_.size());
        dimension_ = n <= 2 ? n : std::max(2u, static_cast<unsigned int>(std::ceil(std::log(static_cast<double>(n)))));
        if (n > 2)
            matrix_.computeRandom(n, dimension_);
    }
    unsigned int getDimension() const override
    {
        return dimension_;
    }
    void defaultCellSizes() override
    {
        if (layout_.size() > 2)
            return;  // inferred from samples
        cellSizes_.assign(dimension_, kTwoPi / ompl::magic::PROJECTION_DIMENSION_SPLITS);
        const auto *compound = space_->as<ob::CompoundStateSpace>();
        unsigned int i = 0;
        for (unsigned int c = 0; c < compound->getSubspaceCount() && i < dimension_; ++c)
        {
            const ob::StateSpace *sub = compound->getSubspace(c).get();
            if (const auto *rv = dynamic_cast<const ob::RealVectorStateSpace *>(sub))
                for (unsigned int k = 0; k < rv->getDimension() && i < dimension_; ++k, ++i)
                    cellSizes_[i] =
                        (rv->getBounds().high[k] - rv->getBounds().low[k]) / ompl::magic::PROJECTION_DIMENSION_SPLITS;
            else
                ++i;  // SO2: a turn
        }
    }
    void project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
    {
        const JointValues q(layout_, state);
        if (layout_.size() <= 2)
            for (unsigned int i = 0; i < dimension_; ++i)
                projection[i] = q[i];
        else
            matrix_.project(q.data(), projection);
    }

private:
    JointStateLayout layout_;
    unsigned int dimension_ = 0;
    ob::ProjectionMatrix matrix_;
};

/// A continuous joint's SO2 space. OMPL 1.5.2's SO2 interpolation can land exactly on π (3.0 to -3.0 halfway),
/// which its own satisfiesBounds() rejects (the range is [-π, π)): every motion through the halfway point of such
/// a pair would be invalid. This one wraps π to -π, the same angle.
class JointSO2StateSpace : public ob::SO2StateSpace
{
public:
    void interpolate(const ob::State *from, const ob::State *to, double t, ob::State *state) const override
    {
        ob::SO2StateSpace::interpolate(from, to, t, state);
        double &v = state->as<StateType>()->value;
        if (v >= M_PI)
            v -= kTwoPi;
    }
};

/// The space of robots with continuous joints: SO2 subspaces for them, real vectors for runs of the others, and
/// the Euclidean distance over all joints (OMPL's compound distance is the sum of the subspaces' distances).
class WrappedJointStateSpace : public ob::CompoundStateSpace
{
public:
    double distance(const ob::State *a, const ob::State *b) const override
    {
        const auto *ca = a->as<ob::CompoundState>();
        const auto *cb = b->as<ob::CompoundState>();
        double sum = 0.0;
        for (unsigned int i = 0; i < componentCount_; ++i)
        {
            const double d = components_[i]->distance(ca->components[i], cb->components[i]);
            sum += d * d;
        }
        return std::sqrt(sum);
    }
    double getMaximumExtent() const override
    {
        double sum = 0.0;
        for (unsigned int i = 0; i < componentCount_; ++i)
        {
            const double e = components_[i]->getMaximumExtent();
            sum += e * e;
        }
        return std::sqrt(sum);
    }
    void registerProjections() override
    {
        registerDefaultProjection(std::make_shared<JointValuesProjection>(this));
    }
};

ob::StateSpacePtr wrappedJointStateSpace(const RobotModel &robot)
{
    const auto &joints = robot.joints();
    auto space = std::make_shared<WrappedJointStateSpace>();
    std::size_t i = 0;
    while (i < joints.size())
    {
        if (joints[i].continuous)
        {
            auto so2 = std::make_shared<JointSO2StateSpace>();
            so2->setName(joints[i].name);
            space->addSubspace(so2, 1.0);
            ++i;
            continue;
        }
        std::size_t end = i;
        while (end < joints.size() && !joints[end].continuous)
            ++end;
        auto run = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(end - i));
        ob::RealVectorBounds bounds(static_cast<unsigned int>(end - i));
        for (std::size_t k = i; k < end; ++k)
        {
            bounds.setLow(k - i, joints[k].lower);
            bounds.setHigh(k - i, joints[k].upper);
            run->setDimensionName(static_cast<unsigned int>(k - i), joints[k].name);
        }
        run->setBounds(bounds);
        run->setName(joints[i].name + (end - i > 1 ? "-" + joints[end - 1].name : std::string()));
        space->addSubspace(run, 1.0);
        i = end;
    }
    space->lock();
    return space;
}

}  // namespace

double wrapAngle(double radians)
{
    double a = std::fmod(radians + M_PI, kTwoPi);
    if (a < 0.0)
        a += kTwoPi;
    return a - M_PI;
}

double angleDifference(double from, double to)
{
    return wrapAngle(to - from);
}

ob::StateSpacePtr makeJointStateSpace(const RobotModel &robot)
{
    const auto &joints = robot.joints();
    ob::StateSpacePtr out;
    if (std::any_of(joints.begin(), joints.end(), [](const JointInfo &j) { return j.continuous; }))
        out = wrappedJointStateSpace(robot);
    else
    {
        auto space = std::make_shared<RealJointStateSpace>(static_cast<unsigned int>(joints.size()));
        ob::RealVectorBounds bounds(static_cast<unsigned int>(joints.size()));
        for (std::size_t i = 0; i < joints.size(); ++i)
        {
            bounds.setLow(i, joints[i].lower);
            bounds.setHigh(i, joints[i].upper);
            space->setDimensionName(static_cast<unsigned int>(i), joints[i].name);
        }
        space->setBounds(bounds);
        out = space;
    }
    out->setName(robot.name() + "_joints");
    return out;
}

JointStateLayout::JointStateLayout(const ob::StateSpace &space)
{
    if (const auto *rv = dynamic_cast<const ob::RealVectorStateSpace *>(&space))
    {
        wraps_.assign(rv->getDimension(), false);
        return;
    }
    const auto *compound = dynamic_cast<const ob::CompoundStateSpace *>(&space);
    if (compound == nullptr)
        throw Error("joint state space '" + space.getName() +
                    "': expected a RealVectorStateSpace or a compound of RealVector and SO2 subspaces");
    contiguous_ = false;
    for (unsigned int c = 0; c < compound->getSubspaceCount(); ++c)
    {
        const ob::StateSpace *sub = compound->getSubspace(c).get();
        if (dynamic_cast<const ob::SO2StateSpace *>(sub) != nullptr)
        {
            slots_.push_back({c, 0, true});
            wraps_.push_back(true);
        }
        else if (const auto *rv = dynamic_cast<const ob::RealVectorStateSpace *>(sub))
            for (unsigned int k = 0; k < rv->getDimension(); ++k)
            {
                slots_.push_back({c, k, false});
                wraps_.push_back(false);
            }
        else
            throw Error("joint state space '" + space.getName() + "': subspace '" + sub->getName() +
                        "' is neither RealVector nor SO2");
    }
}

JointStateLayout JointStateLayout::of(const RobotModel &robot)
{
    return JointStateLayout(*makeJointStateSpace(robot));
}

const double *JointStateLayout::contiguousValues(const ob::State *state)
{
    return state->as<ob::RealVectorStateSpace::StateType>()->values;
}

void JointStateLayout::gather(const ob::State *state, double *out) const
{
    const auto *compound = state->as<ob::CompoundState>();
    for (std::size_t i = 0; i < slots_.size(); ++i)
    {
        const Slot &s = slots_[i];
        const ob::State *part = compound->components[s.component];
        out[i] = s.so2 ? part->as<ob::SO2StateSpace::StateType>()->value :
                         part->as<ob::RealVectorStateSpace::StateType>()->values[s.index];
    }
}

void JointStateLayout::write(const double *q, ob::State *state) const
{
    if (contiguous_)
    {
        std::copy(q, q + wraps_.size(), state->as<ob::RealVectorStateSpace::StateType>()->values);
        return;
    }
    auto *compound = state->as<ob::CompoundState>();
    for (std::size_t i = 0; i < slots_.size(); ++i)
    {
        const Slot &s = slots_[i];
        ob::State *part = compound->components[s.component];
        if (s.so2)
            part->as<ob::SO2StateSpace::StateType>()->value = wrapAngle(q[i]);
        else
            part->as<ob::RealVectorStateSpace::StateType>()->values[s.index] = q[i];
    }
}

std::vector<double> JointStateLayout::values(const ob::State *state) const
{
    std::vector<double> out(size());
    const double *q = read(state, out.data());
    if (q != out.data())
        std::copy(q, q + out.size(), out.begin());
    return out;
}

std::vector<bool> continuousJoints(const RobotModel &robot)
{
    std::vector<bool> out;
    out.reserve(robot.joints().size());
    for (const JointInfo &j : robot.joints())
        out.push_back(j.continuous);
    return out;
}

std::vector<std::vector<double>> unwrapJointPath(const std::vector<std::vector<double>> &path,
                                                 const std::vector<bool> &wraps)
{
    if (std::none_of(wraps.begin(), wraps.end(), [](bool w) { return w; }))
        return path;
    std::vector<std::vector<double>> out = path;
    for (std::size_t i = 1; i < out.size(); ++i)
    {
        if (out[i].size() < wraps.size() || out[i - 1].size() < wraps.size())
            continue;
        for (std::size_t j = 0; j < wraps.size(); ++j)
        {
            // A value already within π of the one before is kept to the last bit (idempotence).
            const double d = out[i][j] - out[i - 1][j];
            if (wraps[j] && (d > M_PI || d < -M_PI))
                out[i][j] -= kTwoPi * std::round(d / kTwoPi);
        }
    }
    return out;
}

std::vector<std::vector<double>> jointPathOf(const JointStateLayout &layout, const ompl::geometric::PathGeometric &path)
{
    std::vector<std::vector<double>> out;
    out.reserve(path.getStateCount());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        out.push_back(layout.values(path.getState(i)));
    return unwrapJointPath(out, layout.wraps());
}

}  // namespace pathlab::core
