#pragma once
/// @file
/// A fixture with a fresh temporary folder per test, removed afterwards.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

namespace pathlab::test
{

/// dir_ is `TMP/pathlab_PREFIX_PID_TESTNAME`, empty at the start of each test.
class TempDirTest : public ::testing::Test
{
protected:
    explicit TempDirTest(std::string prefix) : prefix_(std::move(prefix)) {}
    void SetUp() override
    {
        dir_ =
            std::filesystem::temp_directory_path() / ("pathlab_" + prefix_ + "_" + std::to_string(::getpid()) + "_" +
                                                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override
    {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }

    std::filesystem::path dir_;

private:
    std::string prefix_;
};

}  // namespace pathlab::test
