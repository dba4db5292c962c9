#pragma once
/// @file
/// Node states carved from blocks for plain real-vector spaces (private header).

#include <cstddef>
#include <memory>
#include <typeinfo>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace pathlab::planners::search
{

/// Node states carved from blocks, for a RealVectorStateSpace (or a subclass) whose allocState() makes plain
/// RealVectorStateSpace::StateType states: that makes two heap allocations per state, 9 % of AStar's solve on
/// the paper's planar case 3. States from here are never passed to freeState(); release() frees them all at
/// once. Other spaces get nullptr from allocate(): the caller then asks the space.
class StateArena
{
public:
    StateArena() = default;
    StateArena(const StateArena &) = delete;
    StateArena &operator=(const StateArena &) = delete;

    /// A state of @p space, or nullptr when @p space's states are not plain RealVectorStateSpace::StateType
    /// ones. The arena serves one space between release()s.
    ompl::base::State *allocate(const ompl::base::StateSpace &space)
    {
        if (!checked_)
        {
            checked_ = true;
            // A subclass may make states of its own type; then only the space can make them.
            if (dynamic_cast<const ompl::base::RealVectorStateSpace *>(&space) != nullptr && space.getDimension() > 0)
            {
                ompl::base::State *sample = space.allocState();
                if (typeid(*sample) == typeid(State))
                    dimension_ = space.getDimension();
                space.freeState(sample);
            }
        }
        if (dimension_ == 0)
            return nullptr;
        if (used_ == kBlockStates)
        {
            blocks_.push_back(
                {std::make_unique<State[]>(kBlockStates), std::make_unique<double[]>(kBlockStates * dimension_)});
            used_ = 0;
        }
        Block &b = blocks_.back();
        State *state = &b.states[used_];
        state->values = &b.values[used_ * dimension_];
        ++used_;
        return state;
    }

    /// Frees every state handed out (none may be in use).
    void release()
    {
        blocks_.clear();
        used_ = kBlockStates;
        dimension_ = 0;
        checked_ = false;
    }

    bool empty() const
    {
        return blocks_.empty();
    }

private:
    using State = ompl::base::RealVectorStateSpace::StateType;
    static constexpr std::size_t kBlockStates = 256;
    struct Block
    {
        std::unique_ptr<State[]> states;
        std::unique_ptr<double[]> values;
    };
    std::vector<Block> blocks_;
    std::size_t used_{kBlockStates};
    unsigned int dimension_{0};  // 0: the space's states are not plain ones
    bool checked_{false};
};

}  // namespace pathlab::planners::search
