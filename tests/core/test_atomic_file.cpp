// Issue 6, "Faults and load": a save interrupted at any point leaves the previous file intact. Every step of
// writeFileAtomically() is made to fail in turn (AtomicFaultHook), plus a writer that fails half-way and two
// real system-call failures; after each, the old content is there, no temporary file is left and the error
// names the file.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/types.h>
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
    // The target is a non-empty folder: refused before anything is created, and left as it was.
    fs::create_directories(dir_ / "taken" / "inside");
    try
    {
        writeFileAtomically(dir_ / "taken", "x");
        ADD_FAILURE() << "no error";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("taken: cannot write: it is a folder, not a regular file"),
                  std::string::npos)
            << e.what();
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

/// Issue 16, item 3: a save replaces only a regular file. A FIFO, a device or a folder at the target is refused
/// with the target's kind named, and stays what it was (a FIFO is never opened, so nothing blocks).
TEST_F(AtomicSave, RefusesToReplaceAnythingButARegularFile)
{
    const fs::path fifo = dir_ / "out.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    try
    {
        writeFileAtomically(fifo, "x");
        ADD_FAILURE() << "no error";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("out.json: cannot write: it is a FIFO, not a regular file; refusing"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"out.json"});

    struct stat before
    {
    };
    ASSERT_EQ(::stat("/dev/null", &before), 0);
    try
    {
        writeFileAtomically("/dev/null", "x");
        ADD_FAILURE() << "no error";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("/dev/null: cannot write: it is a character device"), std::string::npos)
            << e.what();
    }
    struct stat after
    {
    };
    ASSERT_EQ(::stat("/dev/null", &after), 0);
    EXPECT_TRUE(S_ISCHR(after.st_mode));
    EXPECT_EQ(after.st_mode, before.st_mode);
}

/// A symbolic link is followed: the file it points to gets the new content, the link stays a link. A link to a
/// FIFO is refused like the FIFO itself, naming where the link points.
TEST_F(AtomicSave, FollowsASymbolicLinkToARegularFileAndRefusesOthers)
{
    fs::create_directories(dir_ / "real");
    const fs::path real = dir_ / "real" / "scene.yaml";
    writeFileAtomically(real, "old\n");
    fs::create_symlink(real, file_);
    writeFileAtomically(file_, "new\n");
    EXPECT_TRUE(fs::is_symlink(file_));
    EXPECT_EQ(fs::read_symlink(file_), real);
    EXPECT_EQ(slurp(real), "new\n");
    EXPECT_EQ(entries(dir_ / "real"), std::vector<std::string>{"scene.yaml"});

    const fs::path fifo = dir_ / "real" / "pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const fs::path link = dir_ / "to-pipe.json";
    fs::create_symlink(fifo, link);
    try
    {
        writeFileAtomically(link, "x");
        ADD_FAILURE() << "no error";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("to-pipe.json: cannot write: " + fifo.string() + " is a FIFO"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_TRUE(fs::is_fifo(fifo));
}

/// A new file's mode comes from the umask; the temporary file is private (0600) until it is complete.
TEST_F(AtomicSave, NewFilesTakeTheUmaskAndTheTemporaryFileIsPrivate)
{
    const mode_t saved = ::umask(027);
    mode_t temporaryMode = 0;
    writeFileAtomically(file_, "x", {},
                        [&](AtomicStep s)
                        {
                            if (s != AtomicStep::Write)
                                return;
                            for (const auto &e : fs::directory_iterator(dir_))
                            {
                                struct stat info
                                {
                                };
                                if (::stat(e.path().c_str(), &info) == 0)
                                    temporaryMode = info.st_mode & 07777;
                            }
                        });
    ::umask(saved);
    EXPECT_EQ(temporaryMode, 0600U);
    struct stat info
    {
    };
    ASSERT_EQ(::stat(file_.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 07777, 0640U);
}

/// Set-id bits of a replaced file are not carried over to the new content.
TEST_F(AtomicSave, DropsSetIdBitsOfTheReplacedFile)
{
    writeFileAtomically(file_, "old\n");
    ASSERT_EQ(::chmod(file_.c_str(), 06755), 0);
    writeFileAtomically(file_, "new\n");
    struct stat info
    {
    };
    ASSERT_EQ(::stat(file_.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 07777, 0755U);
}

}  // namespace
