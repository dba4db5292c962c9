#pragma once
// Adds the lifetime of a scope to a BezierStats time counter.

#include <chrono>

namespace pathlab::planners::bezier
{

/// Adds the lifetime of the scope to a stats counter (seconds).
class ScopedTimer
{
public:
    explicit ScopedTimer(double &total) : total_(total), start_(std::chrono::steady_clock::now()) {}
    ScopedTimer(const ScopedTimer &) = delete;
    ScopedTimer &operator=(const ScopedTimer &) = delete;
    ~ScopedTimer()
    {
        total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    double &total_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace pathlab::planners::bezier
