#include "pathlab/core/ComparisonInputs.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "FileChunks.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::core
{

namespace
{

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;
constexpr std::string_view kHashPrefix = "fnv1a64:";

std::uint64_t mix(std::uint64_t hash, std::string_view bytes)
{
    for (unsigned char c : bytes)
    {
        hash ^= c;
        hash *= kFnvPrime;
    }
    return hash;
}

std::string hashText(std::uint64_t hash)
{
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
    return std::string(kHashPrefix) + hex;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes)
{
    return mix(kFnvOffset, bytes);
}

std::string contentHash(std::string_view bytes)
{
    return hashText(fnv1a64(bytes));
}

bool isContentHash(std::string_view text)
{
    if (text.size() != kHashPrefix.size() + 16 || text.substr(0, kHashPrefix.size()) != kHashPrefix)
        return false;
    return text.substr(kHashPrefix.size()).find_first_not_of("0123456789abcdef") == std::string_view::npos;
}

std::string fileContentHash(const std::filesystem::path &file)
{
    // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
    const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        throw Error(file.string() + ": cannot read to hash it: " + std::strerror(errno));
    struct stat info
    {
    };
    if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode))
    {
        ::close(fd);
        throw Error(file.string() + ": cannot hash it: not a regular file");
    }
    std::uint64_t hash = kFnvOffset;
    detail::readChunks(fd, file.string() + ": cannot read to hash it",
                       [&](std::string_view chunk) { hash = mix(hash, chunk); });
    ::close(fd);
    return hashText(hash);
}

std::vector<std::filesystem::path> robotFiles(const Scene &scene)
{
    // The seam for robots with more files (meshes, SRDF): list them here and they are hashed and checked too.
    std::vector<std::filesystem::path> files;
    if (const UrdfRobot *urdf = scene.urdfRobot())
        files.push_back(urdf->urdfPath);
    return files;
}

std::string plannerConfigHash(const ComparisonSpec &spec, const PlannerConfig &config)
{
    std::ostringstream text;
    text.precision(17);
    text << config.label << '\n' << config.planner << '\n';
    for (const auto &[name, value] : config.params)
        text << name << '=' << value << '\n';
    text << "time_limit=" << (config.timeLimit ? *config.timeLimit : spec.timeLimit) << '\n'
         << "mem_limit=" << spec.memoryLimitMb << '\n'
         << "simplify=" << spec.simplify << '\n';
    return contentHash(text.str());
}

std::string robotFilesHash(const std::vector<InputFile> &files)
{
    std::string text;
    for (const InputFile &file : files)
        text += file.hash + '\n';
    return contentHash(text);
}

RecordedInputs currentInputs(const ComparisonSpec &spec, const std::vector<std::shared_ptr<PlanningProblem>> &problems)
{
    RecordedInputs inputs;
    for (std::size_t i = 0; i < problems.size(); ++i)
    {
        const Scene &scene = problems[i]->scene();
        const bool hasFile = i < spec.scenes.size() && !spec.scenes[i].empty();
        inputs.sceneHashes.push_back(hasFile ? fileContentHash(spec.scenes[i]) : contentHash(emitScene(scene)));
        std::vector<InputFile> robot;
        for (const auto &file : robotFiles(scene))
            robot.push_back({std::filesystem::absolute(file).lexically_normal().string(), fileContentHash(file)});
        inputs.robotFiles.push_back(std::move(robot));
    }
    for (const PlannerConfig &config : spec.planners)
        inputs.plannerHashes[config.label] = plannerConfigHash(spec, config);
    return inputs;
}

void stampInputs(RunRecord &record, const ComparisonSpec &spec, const RunCell &cell)
{
    const RecordedInputs &inputs = spec.inputs;
    if (cell.scene < inputs.sceneHashes.size())
        record.sceneHash = inputs.sceneHashes[cell.scene];
    if (cell.scene < inputs.robotFiles.size())
        record.robotHash = robotFilesHash(inputs.robotFiles[cell.scene]);
    if (cell.planner < spec.planners.size())
        if (const auto it = inputs.plannerHashes.find(spec.planners[cell.planner].label);
            it != inputs.plannerHashes.end())
            record.configHash = it->second;
}

void checkInputsUnchanged(const RecordedInputs &recorded, const RecordedInputs &current, const ComparisonSpec &spec,
                          const std::string &recordedIn, const std::string &what)
{
    auto changed = [&](const std::string &file, const std::string &was, const std::string &now)
    {
        throw Error(what + ": " + file + " changed since the runs in " + recordedIn + " were made (content hash " +
                    was + " there, " + now +
                    " now); mixing runs of both versions in one table would be wrong: "
                    "restore the file, or run a new comparison into another --out");
    };
    for (std::size_t i = 0; i < current.sceneHashes.size(); ++i)
    {
        const std::string scene = i < spec.scenes.size() ? spec.scenes[i] : "scene " + std::to_string(i + 1);
        if (i >= recorded.sceneHashes.size())
            throw Error(what + ": " + recordedIn + " has no content hash of " + scene);
        if (recorded.sceneHashes[i] != current.sceneHashes[i])
            changed(scene, recorded.sceneHashes[i], current.sceneHashes[i]);
        const std::vector<InputFile> none;
        const auto &was = i < recorded.robotFiles.size() ? recorded.robotFiles[i] : none;
        const auto &now = current.robotFiles[i];
        for (std::size_t k = 0; k < now.size() || k < was.size(); ++k)
        {
            if (k >= now.size() || k >= was.size() || was[k].path != now[k].path)
                throw Error(what + ": the robot files of " + scene + " are not those recorded in " + recordedIn + " (" +
                            (k < was.size() ? was[k].path : std::string("none")) + " there, " +
                            (k < now.size() ? now[k].path : std::string("none")) + " now)");
            if (was[k].hash != now[k].hash)
                changed(now[k].path + " (the robot of " + scene + ")", was[k].hash, now[k].hash);
        }
    }
    for (const auto &[label, hash] : current.plannerHashes)
    {
        const auto it = recorded.plannerHashes.find(label);
        if (it == recorded.plannerHashes.end() || it->second != hash)
            throw Error(what + ": planner configuration '" + label + "' is not the one recorded in " + recordedIn);
    }
}

}  // namespace pathlab::core
