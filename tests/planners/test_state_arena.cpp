// StateArena (plugins/src/search/StateArena.h, private): AStar's node states for real-vector spaces, carved from
// blocks. It must hand out states the space's own functions (copyState, distance) treat as the space's, keep
// them apart, and refuse spaces whose states are not plain RealVectorStateSpace::StateType.

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "search/StateArena.h"

namespace ob = ompl::base;
using pathlab::planners::search::StateArena;

namespace
{

/// Like PathLab's joint space: a subclass that changes nothing about its states.
class ProjectionOnlySpace : public ob::RealVectorStateSpace
{
public:
    using ob::RealVectorStateSpace::RealVectorStateSpace;
};

/// A subclass whose states carry more than the values: the arena must not make them.
class TaggedSpace : public ob::RealVectorStateSpace
{
public:
    struct TaggedState : StateType
    {
        int tag = 7;
    };
    using ob::RealVectorStateSpace::RealVectorStateSpace;
    ob::State *allocState() const override
    {
        auto *s = new TaggedState;
        s->values = new double[getDimension()];
        return s;
    }
    void freeState(ob::State *state) const override
    {
        auto *s = static_cast<TaggedState *>(state);
        delete[] s->values;
        delete s;
    }
};

double value(const ob::State *s, unsigned int i)
{
    return s->as<ob::RealVectorStateSpace::StateType>()->values[i];
}

}  // namespace

TEST(StateArena, HandsOutDistinctStatesOfAPlainSpaceAcrossBlocks)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(-1.0, 1.0);
    StateArena arena;
    ob::State *source = space->allocState();
    std::vector<ob::State *> states;
    for (int i = 0; i < 600; ++i)  // more than two blocks
    {
        ob::State *s = arena.allocate(*space);
        ASSERT_NE(s, nullptr);
        for (unsigned int j = 0; j < 3; ++j)
            source->as<ob::RealVectorStateSpace::StateType>()->values[j] = i + 0.25 * j;
        space->copyState(s, source);
        states.push_back(s);
    }
    EXPECT_FALSE(arena.empty());
    for (int i = 0; i < 600; ++i)
        for (unsigned int j = 0; j < 3; ++j)
            ASSERT_EQ(value(states[static_cast<std::size_t>(i)], j), i + 0.25 * j)
                << "state " << i << " overlaps another";
    EXPECT_DOUBLE_EQ(space->distance(states[0], states[1]), std::sqrt(3.0));
    space->freeState(source);
    arena.release();
    EXPECT_TRUE(arena.empty());
}

TEST(StateArena, ServesSubclassesWithPlainStatesOnly)
{
    StateArena arena;
    ProjectionOnlySpace plain(2);
    EXPECT_NE(arena.allocate(plain), nullptr);
    arena.release();

    TaggedSpace tagged(2);
    EXPECT_EQ(arena.allocate(tagged), nullptr);
    EXPECT_EQ(arena.allocate(tagged), nullptr);  // and stays refused until released
    EXPECT_TRUE(arena.empty());
    arena.release();

    auto compound = std::make_shared<ob::CompoundStateSpace>();
    compound->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    compound->addSubspace(std::make_shared<ob::RealVectorStateSpace>(2), 1.0);
    EXPECT_EQ(arena.allocate(*compound), nullptr);
    arena.release();

    // After release() the arena serves another space, of another dimension.
    ob::RealVectorStateSpace five(5);
    ob::State *s = arena.allocate(five);
    ASSERT_NE(s, nullptr);
    s->as<ob::RealVectorStateSpace::StateType>()->values[4] = 3.5;
    EXPECT_EQ(value(s, 4), 3.5);
}
