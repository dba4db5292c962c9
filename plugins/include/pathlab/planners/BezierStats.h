#pragma once
/// @file
/// Counters of the Bezier planners' (and the BezierSmoother's) last run, for benchmarks and logs.

#include <cstddef>

namespace pathlab::planners
{

/// How the last path was produced.
enum class BezierMethod
{
    None,
    PaperCurve,      ///< BezierPaper: the user's control points.
    SingleCurve,     ///< Bezier: one Bézier curve shaped from the straight start–goal curve.
    PiecewiseCurve,  ///< Bezier: C2 piecewise Bézier fitted around a collision-free waypoint sequence.
    Smoothing        ///< BezierSmoother: C2 piecewise Bézier around a given path.
};

/// Counters of the last run.
struct BezierStats
{
    BezierMethod method = BezierMethod::None;
    unsigned int shapingIterations = 0;  ///< Single-curve shaping iterations.
    unsigned int searchRounds = 0;       ///< Waypoint searches started (after the detour).
    unsigned int repairPasses = 0;       ///< Fit-and-repair passes of the piecewise curve.
    std::size_t segments = 0;            ///< Bézier pieces of the returned curve.
    unsigned int degree = 0;             ///< Degree of the returned curve's pieces.
    std::size_t states = 0;              ///< States in the returned path.
    std::size_t checks = 0;              ///< Validity checks asked for (a checkMotion() counts its steps).
    std::size_t fineChecks = 0;          ///< Of which check_substeps interior checks.
    double shapingSeconds = 0.0;         ///< Time in single-curve shaping (including the straight curve).
    double searchSeconds = 0.0;          ///< Time finding waypoints (the detour and the search).
    double shortcutSeconds = 0.0;        ///< Time shortcutting waypoints (within searchSeconds in solve()).
    double fitSeconds = 0.0;             ///< Time fitting and repairing piecewise curves.
};

}  // namespace pathlab::planners
