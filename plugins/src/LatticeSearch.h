#pragma once
/// @file
/// The open-list / closed-set machinery shared by GridAStar, AStar and WorkspaceAStar (private header).
///
/// All three searches are best-first searches over nodes identified by a 64-bit lattice key. They share:
/// - OpenList: a binary min-heap of (f, g, node) with lazy deletion. Decrease-key is replaced by pushing a new
///   entry; an entry is stale when its node is closed or its g no longer matches the node's g. This is faster
///   than an indexed heap for grid searches (no position bookkeeping) and keeps the heap a plain vector.
/// - NodeIndex: lattice key -> node id. A dense array when the key space is small enough (one load per lookup),
///   an open-addressing hash map (linear probing, power-of-two capacity) otherwise. Node records themselves live
///   in a std::vector owned by each search, in creation order, so ids are stable and iteration (planner data,
///   reset) is cheap.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace pathlab::planners::search {

/// Id of "no node" (no parent, key not present).
inline constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();

/// One entry of the open list.
struct OpenEntry
{
    double f;
    double g;
    std::uint32_t node;
};

/// Binary min-heap on f; ties go to the larger g (deeper node: fewer expansions on grids, where many nodes
/// share an f value) and then to the smaller node id, so the expansion order is fully deterministic.
class OpenList
{
public:
    void clear()
    {
        heap_.clear();
    }

    void reserve(std::size_t n)
    {
        heap_.reserve(n);
    }

    bool empty() const
    {
        return heap_.empty();
    }

    std::size_t size() const
    {
        return heap_.size();
    }

    void push(double f, double g, std::uint32_t node)
    {
        // Hand-written sift-up: about 30% faster than std::push_heap with a three-key comparator here.
        std::size_t i = heap_.size();
        heap_.push_back({f, g, node});
        const OpenEntry e = heap_[i];
        while (i > 0)
        {
            const std::size_t parent = (i - 1) / 2;
            if (!before(e, heap_[parent]))
                break;
            heap_[i] = heap_[parent];
            i = parent;
        }
        heap_[i] = e;
    }

    /// Removes and returns the best entry. Precondition: !empty().
    OpenEntry pop()
    {
        const OpenEntry top = heap_.front();
        const OpenEntry last = heap_.back();
        heap_.pop_back();
        const std::size_t n = heap_.size();
        if (n > 0)
        {
            std::size_t i = 0;
            for (;;)
            {
                std::size_t child = 2 * i + 1;
                if (child >= n)
                    break;
                if (child + 1 < n && before(heap_[child + 1], heap_[child]))
                    ++child;
                if (!before(heap_[child], last))
                    break;
                heap_[i] = heap_[child];
                i = child;
            }
            heap_[i] = last;
        }
        return top;
    }

private:
    static bool before(const OpenEntry &a, const OpenEntry &b)
    {
        if (a.f != b.f)
            return a.f < b.f;
        if (a.g != b.g)
            return a.g > b.g;
        return a.node < b.node;
    }

    std::vector<OpenEntry> heap_;
};

/// Maps lattice keys in [0, keySpace) to node ids.
class NodeIndex
{
public:
    /// Forgets all keys and prepares for keys in [0, keySpace). Dense storage is used when
    /// keySpace <= denseLimit; its memory is kept between searches of the same key space and reset in time
    /// proportional to the keys used (not to the key space), so small searches on big lattices stay cheap.
    void reset(std::uint64_t keySpace, std::uint64_t denseLimit)
    {
        const bool dense = keySpace <= denseLimit;
        if (dense)
        {
            if (dense_ && slots_.size() == keySpace)
            {
                if (used_.size() * 8 < slots_.size())
                    for (const std::uint64_t key : used_)
                        slots_[key] = kNoNode;
                else
                    std::fill(slots_.begin(), slots_.end(), kNoNode);
            }
            else
                slots_.assign(keySpace, kNoNode);
            table_.clear();
            table_.shrink_to_fit();
        }
        else
        {
            slots_.clear();
            slots_.shrink_to_fit();
            if (table_.empty())
                table_.assign(kInitialCapacity, Entry{});
            else
                std::fill(table_.begin(), table_.end(), Entry{});
            mask_ = table_.size() - 1;
        }
        dense_ = dense;
        used_.clear();
        count_ = 0;
    }

    bool isDense() const
    {
        return dense_;
    }

    std::size_t size() const
    {
        return dense_ ? used_.size() : count_;
    }

    /// Id stored for @p key, or kNoNode.
    std::uint32_t find(std::uint64_t key) const
    {
        if (dense_)
            return slots_[key];
        for (std::size_t i = hash(key) & mask_;; i = (i + 1) & mask_)
        {
            const Entry &e = table_[i];
            if (e.key == key)
                return e.id;
            if (e.key == kEmptyKey)
                return kNoNode;
        }
    }

    /// Stores @p id for @p key, which must not be present yet.
    void insert(std::uint64_t key, std::uint32_t id)
    {
        if (dense_)
        {
            slots_[key] = id;
            used_.push_back(key);
            return;
        }
        if (2 * (count_ + 1) > table_.size())
            grow();
        place(key, id);
        ++count_;
    }

    /// Releases all memory.
    void release()
    {
        slots_ = {};
        table_ = {};
        used_ = {};
        count_ = 0;
        dense_ = false;
        mask_ = 0;
    }

private:
    static constexpr std::uint64_t kEmptyKey = std::numeric_limits<std::uint64_t>::max();
    static constexpr std::size_t kInitialCapacity = 1024;

    struct Entry
    {
        std::uint64_t key{kEmptyKey};
        std::uint32_t id{kNoNode};
    };

    // splitmix64 finaliser: lattice keys are highly regular (strides), so they need real mixing.
    static std::size_t hash(std::uint64_t x)
    {
        x ^= x >> 30;
        x *= 0xbf58476d1ce4e5b9ULL;
        x ^= x >> 27;
        x *= 0x94d049bb133111ebULL;
        x ^= x >> 31;
        return static_cast<std::size_t>(x);
    }

    void place(std::uint64_t key, std::uint32_t id)
    {
        std::size_t i = hash(key) & mask_;
        while (table_[i].key != kEmptyKey)
            i = (i + 1) & mask_;
        table_[i] = Entry{key, id};
    }

    void grow()
    {
        std::vector<Entry> old;
        old.swap(table_);
        table_.assign(old.size() * 2, Entry{});
        mask_ = table_.size() - 1;
        for (const Entry &e : old)
            if (e.key != kEmptyKey)
                place(e.key, e.id);
    }

    bool dense_{false};
    std::vector<std::uint32_t> slots_;  // dense: key -> id
    std::vector<std::uint64_t> used_;   // dense: keys set since reset()
    std::vector<Entry> table_;          // hashed
    std::size_t mask_{0};
    std::size_t count_{0};
};

}  // namespace pathlab::planners::search
