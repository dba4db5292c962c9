#pragma once
/// @file
/// Node ids and the maps from lattice keys to them (private header).
///
/// All of PathLab's searches identify a node by a 64-bit lattice key and number their node records by a 32-bit id.
/// - StampedTable: key-indexed records with O(1) reset (generation stamps) and the closed flag in the stamp: the
///   closed set of a dense search. GridAStar keeps its nodes in one, indexed by cell, so a node's neighbours'
///   records are a few cache lines apart.
/// - NodeIndex: lattice key -> node id. A StampedTable when the key space is small enough (one load per lookup), an
///   open-addressing hash map (linear probing, power-of-two capacity) otherwise.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace pathlab::planners::search
{

/// Id of "no node" (no parent, key not present).
inline constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();

/// Key spaces up to this size use a dense key -> id table (8 MB: id and stamp per key); larger ones a hash map.
inline constexpr std::uint64_t kDenseKeyLimit = std::uint64_t{1} << 20;

/// Keys must fit 63 bits; a lattice or grid with more nodes is too fine for PathLab's searches.
inline constexpr std::uint64_t kMaxKeySpace = std::uint64_t{1} << 62;

/// Key-indexed records for a dense key space, with O(1) reset: a slot is live only while its stamp belongs to
/// the current generation, so a new search never clears the array. The stamp also carries the closed flag
/// (generation: open, generation + 1: closed), keeping a node's record, membership and closed state in one
/// cache line. This is the closed set of GridAStar and the dense mode of NodeIndex.
template <class T>
class StampedTable
{
public:
    /// Forgets every record and prepares for keys in [0, size).
    void reset(std::size_t size)
    {
        if (slots_.size() != size)
        {
            slots_.assign(size, Slot{});
            generation_ = kFirstGeneration;
            return;
        }
        generation_ += 2;
        if (generation_ < kFirstGeneration)  // wrapped after 2^31 searches: really clear once
        {
            std::fill(slots_.begin(), slots_.end(), Slot{});
            generation_ = kFirstGeneration;
        }
    }

    void release()
    {
        slots_ = {};
        generation_ = kFirstGeneration;
    }

    std::size_t capacity() const
    {
        return slots_.size();
    }

    bool contains(std::size_t key) const
    {
        return (slots_[key].stamp | 1U) == (generation_ | 1U);
    }

    bool isClosed(std::size_t key) const
    {
        return slots_[key].stamp == generation_ + 1;
    }

    /// Marks @p key live (open) and returns its record, left as it was: the caller initialises it.
    T &insert(std::size_t key)
    {
        slots_[key].stamp = generation_;
        return slots_[key].value;
    }

    void close(std::size_t key)
    {
        slots_[key].stamp = generation_ + 1;
    }

    /// Record of a live key.
    T &operator[](std::size_t key)
    {
        return slots_[key].value;
    }

    const T &operator[](std::size_t key) const
    {
        return slots_[key].value;
    }

private:
    static constexpr std::uint32_t kFirstGeneration = 2;

    struct Slot
    {
        T value{};
        std::uint32_t stamp{0};
    };

    std::vector<Slot> slots_;
    std::uint32_t generation_{kFirstGeneration};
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
        dense_ = keySpace <= denseLimit;
        count_ = 0;
        if (dense_)
        {
            slots_.reset(static_cast<std::size_t>(keySpace));
            table_.clear();
            table_.shrink_to_fit();
        }
        else
        {
            slots_.release();
            if (table_.empty())
                table_.assign(kInitialCapacity, Entry{});
            else
                std::fill(table_.begin(), table_.end(), Entry{});
            mask_ = table_.size() - 1;
        }
    }

    bool isDense() const
    {
        return dense_;
    }

    std::size_t size() const
    {
        return count_;
    }

    /// Id stored for @p key, or kNoNode.
    std::uint32_t find(std::uint64_t key) const
    {
        if (dense_)
            return slots_.contains(key) ? slots_[key] : kNoNode;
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
        ++count_;
        if (dense_)
        {
            slots_.insert(key) = id;
            return;
        }
        if (2 * count_ > table_.size())
            grow();
        place(key, id);
    }

    /// Releases all memory.
    void release()
    {
        slots_.release();
        table_ = {};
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
    StampedTable<std::uint32_t> slots_;  // dense: key -> id
    std::vector<Entry> table_;           // hashed
    std::size_t mask_{0};
    std::size_t count_{0};
};

}  // namespace pathlab::planners::search
