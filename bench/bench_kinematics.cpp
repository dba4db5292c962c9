// Kinematics speed of the Lab-Volt 5250: URDF forward kinematics (tool pose, all links), closed-form IK,
// position-only IK, damped least squares, and the planners' ToolKinematics adapter. OMPL has no kinematics
// of its own; its per-state sampling and interpolation of the same 5-D joint space are timed for scale.
//
// Targets (issue 2): FK <= 0.3 us, closed-form IK <= 1 us (medians on the 2-core build machine). Run:
//   build-kin/bin/bench_kinematics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "pathlab/core/Kinematics.h"
#include "pathlab/core/RobotModel.h"
#include "pathlab/core/ToolKinematics5250.h"

using namespace pathlab::core;
using K = LabVolt5250Kinematics;

namespace
{

constexpr std::size_t kSamples = 1024;  // cycle through many inputs so branch prediction cannot memorise one

std::shared_ptr<const RobotModel> robot()
{
    static const auto model = std::make_shared<const RobotModel>(RobotModel::loadUrdfFile(
        std::filesystem::path(PATHLAB_SOURCE_DIR) / "scenes/robots/labvolt5250/labvolt5250.urdf", "tcp"));
    return model;
}

const K &kinematics()
{
    static const K k(*robot());
    return k;
}

const std::vector<K::Joints> &configurations()
{
    static const std::vector<K::Joints> qs = []
    {
        std::mt19937 rng(1);
        std::vector<K::Joints> out(kSamples);
        for (auto &q : out)
            for (std::size_t i = 0; i < 5; ++i)
                q[i] =
                    std::uniform_real_distribution<double>(robot()->joints()[i].lower, robot()->joints()[i].upper)(rng);
        return out;
    }();
    return qs;
}

void BM_FkToolPose(benchmark::State &state)
{
    const RobotModel &m = *robot();
    const auto &qs = configurations();
    std::size_t i = 0;
    for (auto _ : state)
    {
        Eigen::Isometry3d pose = m.toolPose(qs[i].data());
        benchmark::DoNotOptimize(pose);
        i = (i + 1) % kSamples;
    }
}
BENCHMARK(BM_FkToolPose);

void BM_FkAllLinks(benchmark::State &state)
{
    const RobotModel &m = *robot();
    const auto &qs = configurations();
    std::vector<Eigen::Isometry3d> poses(m.links().size());
    std::size_t i = 0;
    for (auto _ : state)
    {
        m.linkPoses(qs[i].data(), poses.data());
        benchmark::DoNotOptimize(poses.data());
        benchmark::ClobberMemory();
        i = (i + 1) % kSamples;
    }
    state.counters["links"] = static_cast<double>(m.links().size());
}
BENCHMARK(BM_FkAllLinks);

// Reference: the same chain as plain Eigen Isometry3d products (what the precomputed steps save).
void BM_FkToolPoseNaiveEigen(benchmark::State &state)
{
    const RobotModel &m = *robot();
    const auto &qs = configurations();
    std::size_t i = 0;
    for (auto _ : state)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        for (int l : m.toolChain())
        {
            const Link &link = m.links()[static_cast<std::size_t>(l)];
            if (link.parent < 0)
                continue;
            pose = pose * link.jointOrigin;
            if (link.joint >= 0)
                pose = pose * Eigen::AngleAxisd(qs[i][static_cast<std::size_t>(link.joint)], link.axis);
        }
        benchmark::DoNotOptimize(pose);
        i = (i + 1) % kSamples;
    }
}
BENCHMARK(BM_FkToolPoseNaiveEigen);

void BM_IkClosedFormTarget(benchmark::State &state)
{
    const K &k = kinematics();
    std::vector<K::Target> targets;
    for (const auto &q : configurations())
        targets.push_back(k.target(q));
    std::size_t i = 0, solutions = 0;
    for (auto _ : state)
    {
        const K::Result r = k.solve(targets[i]);
        benchmark::DoNotOptimize(r.count);
        solutions += r.count;
        i = (i + 1) % kSamples;
    }
    state.counters["solutions"] =
        benchmark::Counter(static_cast<double>(solutions), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_IkClosedFormTarget);

void BM_IkClosedFormPose(benchmark::State &state)
{
    const K &k = kinematics();
    std::vector<Eigen::Isometry3d> poses;
    for (const auto &q : configurations())
        poses.push_back(robot()->toolPose(q.data()));
    std::size_t i = 0;
    for (auto _ : state)
    {
        const K::Result r = k.solve(poses[i]);
        benchmark::DoNotOptimize(r.count);
        i = (i + 1) % kSamples;
    }
}
BENCHMARK(BM_IkClosedFormPose);

void BM_IkPositionOnly(benchmark::State &state)
{
    const K &k = kinematics();
    std::vector<Eigen::Vector3d> points;
    for (const auto &q : configurations())
        points.push_back(k.target(q).position);
    std::size_t i = 0;
    for (auto _ : state)
    {
        const K::Result r = k.solvePosition(points[i]);
        benchmark::DoNotOptimize(r.count);
        i = (i + 1) % kSamples;
    }
}
BENCHMARK(BM_IkPositionOnly)->Unit(benchmark::kMicrosecond);

// Seeded with a configuration 1-2 cm of tool motion away, as along a planned path.
void BM_IkPositionOnlySeeded(benchmark::State &state)
{
    const K &k = kinematics();
    std::vector<Eigen::Vector3d> points;
    std::vector<K::Joints> seeds;
    for (const auto &q : configurations())
    {
        K::Joints s = q;
        for (std::size_t j = 0; j < 4; ++j)
            s[j] += 0.02;
        points.push_back(k.target(q).position);
        seeds.push_back(s);
    }
    std::size_t i = 0;
    for (auto _ : state)
    {
        K::PositionOptions options;
        options.seed = seeds[i].data();
        const K::Result r = k.solvePosition(points[i], options);
        benchmark::DoNotOptimize(r.count);
        i = (i + 1) % kSamples;
    }
}
BENCHMARK(BM_IkPositionOnlySeeded)->Unit(benchmark::kMicrosecond);

void BM_ToolKinematicsInverseSeeded(benchmark::State &state)
{
    const LabVolt5250ToolKinematics tk(robot());
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(5);
    space->setBounds(-4, 4);
    ompl::base::ScopedState<ompl::base::RealVectorStateSpace> seed(space), result(space);
    const auto &qs = configurations();
    std::size_t i = 0;
    for (auto _ : state)
    {
        for (unsigned int j = 0; j < 5; ++j)
            seed[j] = qs[i][j] + 0.02;
        const bool ok = tk.inverse(kinematics().target(qs[i]).position, seed.get(), result.get());
        benchmark::DoNotOptimize(ok);
        i = (i + 1) % kSamples;
    }
}
BENCHMARK(BM_ToolKinematicsInverseSeeded)->Unit(benchmark::kMicrosecond);

// Damped least squares from a configuration 0.1 rad away per joint (a warm start), and from the zero pose.
void dls(benchmark::State &state, bool pose, bool warm)
{
    const NumericalIk ik(robot());
    const auto &qs = configurations();
    std::size_t i = 0, converged = 0;
    for (auto _ : state)
    {
        Eigen::VectorXd start = Eigen::VectorXd::Zero(5);
        if (warm)
            for (int j = 0; j < 5; ++j)
                start[j] = qs[i][static_cast<std::size_t>(j)] + (j % 2 ? 0.1 : -0.1);
        const Eigen::Isometry3d target = robot()->toolPose(qs[i].data());
        const NumericalIkResult r = pose ? ik.solvePose(target, start) : ik.solvePosition(target.translation(), start);
        converged += r.converged ? 1 : 0;
        benchmark::DoNotOptimize(r.q.data());
        i = (i + 1) % kSamples;
    }
    state.counters["converged"] =
        benchmark::Counter(static_cast<double>(converged), benchmark::Counter::kAvgIterations);
}
void BM_DlsPositionWarm(benchmark::State &state)
{
    dls(state, false, true);
}
void BM_DlsPoseWarm(benchmark::State &state)
{
    dls(state, true, true);
}
void BM_DlsPositionFromZero(benchmark::State &state)
{
    dls(state, false, false);
}
void BM_DlsPoseFromZero(benchmark::State &state)
{
    dls(state, true, false);
}
BENCHMARK(BM_DlsPositionWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DlsPoseWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DlsPositionFromZero)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DlsPoseFromZero)->Unit(benchmark::kMicrosecond);

// OMPL's own per-state costs in the same 5-D joint space, for scale.
void BM_OmplSampleUniform5D(benchmark::State &state)
{
    ompl::RNG::setSeed(1);
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(5);
    space->setBounds(-2.7, 2.7);
    auto sampler = space->allocDefaultStateSampler();
    ompl::base::ScopedState<ompl::base::RealVectorStateSpace> s(space);
    for (auto _ : state)
    {
        sampler->sampleUniform(s.get());
        benchmark::DoNotOptimize(s[0]);
    }
}
BENCHMARK(BM_OmplSampleUniform5D);

void BM_OmplInterpolate5D(benchmark::State &state)
{
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(5);
    space->setBounds(-2.7, 2.7);
    ompl::base::ScopedState<ompl::base::RealVectorStateSpace> a(space), b(space), c(space);
    for (unsigned int j = 0; j < 5; ++j)
    {
        a[j] = 0.1 * j;
        b[j] = -0.2 * j;
    }
    double t = 0.0;
    for (auto _ : state)
    {
        space->interpolate(a.get(), b.get(), t, c.get());
        benchmark::DoNotOptimize(c[0]);
        t = t > 0.99 ? 0.0 : t + 0.01;
    }
}
BENCHMARK(BM_OmplInterpolate5D);

}  // namespace

BENCHMARK_MAIN();
