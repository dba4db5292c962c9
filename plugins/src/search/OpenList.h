#pragma once
/// @file
/// The open list of PathLab's best-first searches (GridAStar, and the shell AStar and WorkspaceAStar drive):
/// a 4-ary min-heap of (f, node) with lazy deletion (private header).
///
/// Decrease-key is replaced by pushing a new entry; the search skips an entry whose node is closed or whose f is
/// no longer the node's. This is faster than an indexed heap for grid searches (no position bookkeeping) and keeps
/// the heap a plain vector.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pathlab::planners::search
{

/// One entry of the open list: 16 bytes, so a 4-ary heap's children share one cache line, and ordered by two
/// unsigned integers so comparisons compile to flag arithmetic and conditional moves, not branches (which child
/// of a heap node is smallest is unpredictable; mispredictions were most of a grid search's time).
///
/// - `fKey`: the bits of f. For the non-negative doubles a search produces, their order as integers is the
///   numeric order, and equal f gives equal keys.
/// - `rest`: the complemented bits of g as a float (larger g first: deeper nodes break f ties, which saves
///   expansions on grids) above the node id (then smaller id first: deterministic order).
///
/// An entry holds no exact g: a search detects a stale entry from its node record (GridAStar: the node is
/// closed, since g only decreases and the better entry pops first; AStar: the node's f changed).
struct OpenEntry
{
    std::uint64_t fKey;
    std::uint64_t rest;

    double f() const
    {
        return std::bit_cast<double>(fKey);
    }

    std::uint32_t node() const
    {
        return static_cast<std::uint32_t>(rest);
    }
};

/// 4-ary min-heap on f; ties go to the larger g (deeper node: fewer expansions on grids, where many nodes share
/// an f value) and then to the smaller node id, so the expansion order is fully deterministic.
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

    /// @p f and @p g must be >= 0 (as in any search with non-negative costs and heuristic).
    void push(double f, double g, std::uint32_t node)
    {
        const std::uint32_t tie = ~std::bit_cast<std::uint32_t>(static_cast<float>(g));
        const OpenEntry e{std::bit_cast<std::uint64_t>(f + 0.0), (static_cast<std::uint64_t>(tie) << 32) | node};
        std::size_t i = heap_.size();
        heap_.push_back(e);
        while (i > 0)
        {
            const std::size_t parent = (i - 1) / kArity;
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
                const std::size_t first = kArity * i + 1;
                if (first >= n)
                    break;
                std::size_t best = first;
                if (first + kArity <= n)
                {
                    // Full set of children: a branch-free tournament (conditional moves). Which child is smallest
                    // is data-dependent and unpredictable; branches here cost more than the comparisons.
                    // Index arithmetic on the comparison results: GCC turns `?:` on them into branches.
                    const std::size_t a = first + static_cast<std::size_t>(before(heap_[first + 1], heap_[first]));
                    const std::size_t b =
                        first + 2 + static_cast<std::size_t>(before(heap_[first + 3], heap_[first + 2]));
                    const std::size_t takeB = 0 - static_cast<std::size_t>(before(heap_[b], heap_[a]));
                    best = a ^ ((a ^ b) & takeB);
                }
                else
                    for (std::size_t c = first + 1; c < n; ++c)
                        best = before(heap_[c], heap_[best]) ? c : best;
                if (!before(heap_[best], last))
                    break;
                heap_[i] = heap_[best];
                i = best;
            }
            heap_[i] = last;
        }
        return top;
    }

private:
    static constexpr std::size_t kArity = 4;

    // One 128-bit unsigned comparison (cmp + sbb on x86-64), no branches.
    __extension__ using Key = unsigned __int128;

    static bool before(const OpenEntry &a, const OpenEntry &b)
    {
        return ((static_cast<Key>(a.fKey) << 64) | a.rest) < ((static_cast<Key>(b.fKey) << 64) | b.rest);
    }

    std::vector<OpenEntry> heap_;
};

}  // namespace pathlab::planners::search
