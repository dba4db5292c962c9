#pragma once
/// @file
/// The OMPL state space of a RobotModel's joints, and the one conversion between its states and joint vectors.
///
/// Continuous joints wrap around: in the state space they are OMPL SO2 angles, so distance, interpolation,
/// sampling and bounds take the short way round (3.0 rad to -3.0 rad is 0.28 rad, not 6.0). Everything that reads
/// a state as a plain joint vector (validity checking, motion validation, metrics, time parameterization, JSON
/// output, rendering) goes through JointStateLayout, and every joint path handed on as vectors is unwrapped with
/// unwrapJointPath(), so straight-line interpolation between its waypoints is OMPL's interpolation of the states.

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include <ompl/base/StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "pathlab/core/RobotModel.h"

namespace pathlab::core
{

/// Joint state space of @p robot, with dimension names set to the joint names.
///
/// - No continuous joint (the 5250, every point robot): a RealVectorStateSpace, one dimension per actuated joint,
///   bounded by the URDF limits. Its default projection of 1- and 2-D spaces is the identity (OMPL 1.5.2's own
///   one reads the wrong number of values).
/// - Some continuous joints: a CompoundStateSpace whose subspaces are, in joint order, an SO2StateSpace for each
///   continuous joint and one RealVectorStateSpace for each run of other joints. Its distance is Euclidean over
///   the per-joint differences (SO2: the short way, at most π), not OMPL's sum over subspaces, so path lengths
///   mean the same as in the real-vector space; its maximum extent is sqrt(Σ extent²) accordingly.
///   Interpolation, sampling and bounds are the subspaces' own. Its default projection is the joint values
///   (identity up to 2 joints, a random linear projection above, as OMPL does for real vectors).
ompl::base::StateSpacePtr makeJointStateSpace(const RobotModel &robot);

/// An angle in SO2's range [-π, π).
double wrapAngle(double radians);

/// The signed short-way difference @p to − @p from of two angles, in [-π, π).
double angleDifference(double from, double to);

/// How joint values sit in a state of a joint state space: contiguous (a RealVectorStateSpace) or spread over
/// the RealVector and SO2 subspaces of a compound space (makeJointStateSpace() with continuous joints). The one
/// conversion between OMPL states and joint vectors. Thread-safe; reading a contiguous state is a pointer.
class JointStateLayout
{
public:
    JointStateLayout() = default;
    /// The layout of @p space. @throws Error for a space that is neither a RealVectorStateSpace nor a compound
    /// of RealVectorStateSpace and SO2StateSpace subspaces.
    explicit JointStateLayout(const ompl::base::StateSpace &space);
    /// The layout of makeJointStateSpace(@p robot)'s states.
    static JointStateLayout of(const RobotModel &robot);

    /// Joint values per state.
    std::size_t size() const
    {
        return wraps_.size();
    }
    /// True when states are plain RealVectorStateSpace::StateType arrays (no continuous joint).
    bool contiguous() const
    {
        return contiguous_;
    }
    /// Per joint: true for an SO2 value (a continuous joint), which wraps around.
    const std::vector<bool> &wraps() const
    {
        return wraps_;
    }
    /// True when some joint wraps around.
    bool anyWraps() const
    {
        return !contiguous_;
    }

    /// The joint values of @p state: a pointer into the state when contiguous(), else copied into @p scratch
    /// (size() doubles).
    const double *read(const ompl::base::State *state, double *scratch) const
    {
        if (contiguous_)
            return contiguousValues(state);
        gather(state, scratch);
        return scratch;
    }
    /// Copies size() values from @p q into @p state, wrapping continuous joints into [-π, π).
    void write(const double *q, ompl::base::State *state) const;
    /// The joint values of @p state as a vector.
    std::vector<double> values(const ompl::base::State *state) const;

private:
    /// Where joint i lives in a compound state: subspace @ref component, value @ref index of it.
    struct Slot
    {
        unsigned int component = 0;
        unsigned int index = 0;
        bool so2 = false;
    };

    static const double *contiguousValues(const ompl::base::State *state);
    void gather(const ompl::base::State *state, double *out) const;

    bool contiguous_ = true;
    std::vector<bool> wraps_;
    std::vector<Slot> slots_;
};

/// The joint values of one state, read through a JointStateLayout without allocating (up to kInline joints).
class JointValues
{
public:
    static constexpr std::size_t kInline = 32;

    JointValues(const JointStateLayout &layout, const ompl::base::State *state)
    {
        double *scratch = local_.data();
        if (!layout.contiguous() && layout.size() > kInline)
        {
            heap_.resize(layout.size());
            scratch = heap_.data();
        }
        data_ = layout.read(state, scratch);
    }
    JointValues(const JointValues &) = delete;
    JointValues &operator=(const JointValues &) = delete;

    const double *data() const
    {
        return data_;
    }
    double operator[](std::size_t i) const
    {
        return data_[i];
    }

private:
    const double *data_ = nullptr;
    std::array<double, kInline> local_;
    std::vector<double> heap_;
};

/// Per joint of @p robot: true for a continuous joint.
std::vector<bool> continuousJoints(const RobotModel &robot);

/// @p path with every joint flagged in @p wraps unwrapped: the first waypoint as given, each next value the one
/// before plus the short-way difference (|Δ| ≤ π), so straight-line interpolation between waypoints is OMPL's
/// SO2 interpolation. Other joints are copied. Idempotent; a path without flagged joints is returned as is.
/// Waypoints shorter than @p wraps are left as they are (the callers' size checks report them).
std::vector<std::vector<double>> unwrapJointPath(const std::vector<std::vector<double>> &path,
                                                 const std::vector<bool> &wraps);

/// The joint vectors of @p path's states, read through @p layout and unwrapped.
std::vector<std::vector<double>> jointPathOf(const JointStateLayout &layout,
                                             const ompl::geometric::PathGeometric &path);

}  // namespace pathlab::core
