#pragma once
// States of one SpaceInformation, allocated and freed without new/delete, and spare states kept from solve to
// solve so that tracing curves node by node does not allocate.

#include <algorithm>
#include <cstddef>
#include <vector>

#include <ompl/base/SpaceInformation.h>

namespace pathlab::planners::bezier
{

/// Spare states of one planner, kept from solve to solve so that tracing curves node by node does not
/// allocate (allocState() is two heap allocations per state). Freed by the planner's clear() and destructor.
class StateCache
{
public:
    explicit StateCache(const ompl::base::SpaceInformation *si) : si_(si) {}
    StateCache(const StateCache &) = delete;
    StateCache &operator=(const StateCache &) = delete;
    ~StateCache()
    {
        for (ompl::base::State *s : spare_)
            si_->freeState(s);
    }
    ompl::base::State *get()
    {
        if (spare_.empty())
            return si_->allocState();
        ompl::base::State *s = spare_.back();
        spare_.pop_back();
        return s;
    }
    void put(ompl::base::State *s)
    {
        if (spare_.size() < kMaxSpare)
            spare_.push_back(s);
        else
            si_->freeState(s);
    }

private:
    static constexpr std::size_t kMaxSpare = 1 << 16;
    const ompl::base::SpaceInformation *si_;
    std::vector<ompl::base::State *> spare_;
};

/// States allocated from one SpaceInformation and freed with the list (allocState/freeState, no new/delete),
/// or taken from and given back to a StateCache. clear() keeps the states for the next push()es, so a list
/// that is filled again and again (a curve traced node by node, candidate after candidate) allocates only
/// while it grows.
class StateList
{
public:
    explicit StateList(const ompl::base::SpaceInformation *si, StateCache *cache = nullptr) : si_(si), cache_(cache) {}
    StateList(const StateList &) = delete;
    StateList &operator=(const StateList &) = delete;
    StateList(StateList &&other) noexcept
      : si_(other.si_), cache_(other.cache_), states_(std::move(other.states_)), size_(other.size_)
    {
        other.states_.clear();
        other.size_ = 0;
    }
    StateList &operator=(StateList &&other) noexcept
    {
        if (this != &other)
        {
            freeAll();
            si_ = other.si_;
            cache_ = other.cache_;
            states_ = std::move(other.states_);
            size_ = other.size_;
            other.states_.clear();
            other.size_ = 0;
        }
        return *this;
    }
    ~StateList()
    {
        freeAll();
    }

    ompl::base::State *push()
    {
        if (size_ == states_.size())
        {
            if (states_.size() == states_.capacity())  // grow first, so push_back cannot throw and leak the state
                states_.reserve(std::max<std::size_t>(16, 2 * states_.capacity()));
            states_.push_back(cache_ ? cache_->get() : si_->allocState());
        }
        return states_[size_++];
    }
    ompl::base::State *push(const ompl::base::State *state)
    {
        ompl::base::State *copy = push();
        si_->copyState(copy, state);
        return copy;
    }
    /// Forgets the states but keeps them allocated for reuse.
    void clear()
    {
        size_ = 0;
    }
    /// Drops the last state (kept allocated for reuse).
    void pop()
    {
        if (size_ > 0)
            --size_;
    }
    /// Moves all of @p other's states to the end of this list (no copies).
    void splice(StateList &other)
    {
        states_.reserve(states_.size() + other.size_);
        states_.insert(states_.begin() + static_cast<std::ptrdiff_t>(size_), other.states_.begin(),
                       other.states_.begin() + static_cast<std::ptrdiff_t>(other.size_));
        size_ += other.size_;
        other.states_.erase(other.states_.begin(), other.states_.begin() + static_cast<std::ptrdiff_t>(other.size_));
        other.size_ = 0;
    }
    /// Hands the states over to the caller (e.g. a PathGeometric, which frees its states).
    std::vector<ompl::base::State *> release()
    {
        std::vector<ompl::base::State *> out(states_.begin(), states_.begin() + static_cast<std::ptrdiff_t>(size_));
        states_.erase(states_.begin(), states_.begin() + static_cast<std::ptrdiff_t>(size_));
        size_ = 0;
        return out;
    }
    std::size_t size() const
    {
        return size_;
    }
    bool empty() const
    {
        return size_ == 0;
    }
    ompl::base::State *operator[](std::size_t i) const
    {
        return states_[i];
    }
    ompl::base::State *back() const
    {
        return states_[size_ - 1];
    }

private:
    void freeAll()
    {
        for (ompl::base::State *s : states_)
            if (cache_)
                cache_->put(s);
            else
                si_->freeState(s);
        states_.clear();
        size_ = 0;
    }

    const ompl::base::SpaceInformation *si_;
    StateCache *cache_ = nullptr;
    std::vector<ompl::base::State *> states_;  // [0, size_) in use, the rest allocated spares
    std::size_t size_ = 0;
};

}  // namespace pathlab::planners::bezier
