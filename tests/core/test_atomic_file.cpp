// Issue 6, "Faults and load": a save interrupted at any point leaves the previous file intact. Every step of
// writeFileAtomically() is made to fail in turn (AtomicFaultHook), plus a writer that fails half-way and two
// real system-call failures; after each, the old content is there, no temporary file is left and the error
// names the file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Error.h"

using namespace pathlab::core;
namespace fs = std::filesystem;

namespace
{

std::string slurp(const fs::path &file)
{
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> entries(const fs::path &dir)
{
    std::vector<std::string> names;
    for (const auto &e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

class AtomicSave : public ::testing::Test
{
protected:
    void SetUp() override
    {
        std::string pattern = (fs::temp_directory_path() / "pathlab-atomic-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        dir_ = pattern;
        file_ = dir_ / "results.json";
    }
    void TearDown() override
    {
        fs::remove_all(dir_);
    }
    fs::path dir_, file_;
};

const char *stepName(AtomicStep s)
{
    switch (s)
    {
        case AtomicStep::Create:
            return "create";
        case AtomicStep::Write:
            return "write";
        case AtomicStep::Sync:
            return "fsync";
        case AtomicStep::Close:
            return "close";
        case AtomicStep::Rename:
            return "rename";
    }
    return "?";
}

TEST_F(AtomicSave, FailureAtEveryStepKeepsThePreviousFile)
{
    const std::string previous = "{\"the\": \"previous file\"}\n";
    const std::string next(100000, 'n');  // bigger than one write, so a partial temp file would show
    int stepsSeen = 0;
    for (AtomicStep failAt :
         {AtomicStep::Create, AtomicStep::Write, AtomicStep::Sync, AtomicStep::Close, AtomicStep::Rename})
    {
        SCOPED_TRACE(stepName(failAt));
        for (bool existed : {true, false})
        {
            fs::remove(file_);
            if (existed)
                writeFileAtomically(file_, previous);
            bool reached = false;
            const AtomicFaultHook fault = [&](AtomicStep s)
            {
                if (s == failAt)
                {
                    reached = true;
                    throw std::runtime_error(std::string("simulated ") + stepName(s) + " failure");
                }
            };
            try
            {
                writeFileAtomically(file_, next, {}, fault);
                ADD_FAILURE() << "the save did not report the failure";
            }
            catch (const Error &e)
            {
                EXPECT_NE(std::string(e.what()).find(file_.string()), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find(std::string("simulated ") + stepName(failAt)), std::string::npos)
                    << e.what();
            }
            EXPECT_TRUE(reached);
            stepsSeen += reached;
            if (existed)
            {
                EXPECT_EQ(slurp(file_), previous);
                EXPECT_EQ(entries(dir_), std::vector<std::string>{"results.json"}) << "a temporary file was left";
            }
            else
            {
                EXPECT_FALSE(fs::exists(file_)) << "a failed first save left a file";
                EXPECT_TRUE(entries(dir_).empty()) << "a temporary file was left";
            }
        }
    }
    EXPECT_EQ(stepsSeen, 10);
    // Without faults the same save goes through.
    writeFileAtomically(file_, next);
    EXPECT_EQ(slurp(file_), next);
}

TEST_F(AtomicSave, WriterFailingHalfWayKeepsThePreviousFile)
{
    writeFileAtomically(file_, "old\n");
    const FileWriter half = [](int fd, std::string_view bytes)
    {
        ASSERT_EQ(::write(fd, bytes.data(), bytes.size() / 2), static_cast<ssize_t>(bytes.size() / 2));
        throw std::runtime_error("No space left on device");
    };
    EXPECT_THROW(writeFileAtomically(file_, std::string(5000, 'x'), half), Error);
    EXPECT_EQ(slurp(file_), "old\n");
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"results.json"});
}

TEST_F(AtomicSave, RealSystemCallFailuresKeepEverything)
{
    // mkstemp fails: the folder does not exist.
    try
    {
        writeFileAtomically(dir_ / "missing" / "x.json", "x");
        ADD_FAILURE() << "no error";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("missing/x.json: cannot write"), std::string::npos) << e.what();
    }
    // rename fails: the target is a non-empty folder, which is left as it was.
    fs::create_directories(dir_ / "taken" / "inside");
    try
    {
        writeFileAtomically(dir_ / "taken", "x");
        ADD_FAILURE() << "no error";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("previous file left intact"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_directory(dir_ / "taken" / "inside"));
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"taken"});
}

TEST_F(AtomicSave, KeepsThePermissionsOfTheReplacedFile)
{
    writeFileAtomically(file_, "old\n");
    fs::permissions(file_, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    writeFileAtomically(file_, "new\n");
    EXPECT_EQ(fs::status(file_).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

}  // namespace
