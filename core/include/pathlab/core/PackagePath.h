#pragma once
/// @file
/// Where the files a robot description or a scene names are found: `package://NAME/rest` through a package path
/// (ROS's convention), `file://` URIs, and paths relative to the file that names them.

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace pathlab::core
{

/// An ordered list of folders that hold packages. A package is a folder matched by the `<name>` of its
/// `package.xml` or, without one, by its own name; a listed folder may be a package itself or hold packages
/// (searched three levels down, not inside packages, as rospack and ament do). Earlier folders win.
///
/// Copies share the index of packages found so far; all methods are thread-safe.
class PackagePath
{
public:
    /// No folders: only file paths and `file://` resolve.
    PackagePath();
    /// Exactly @p folders (no environment).
    explicit PackagePath(std::vector<std::filesystem::path> folders);

    /// @p first (a scene's `packages:`, resolved), then the folders of `PATHLAB_PACKAGE_PATH`, `ROS_PACKAGE_PATH`
    /// (both `:`-separated) and each `share/` of `AMENT_PREFIX_PATH`, in that order.
    static PackagePath fromEnvironment(std::vector<std::filesystem::path> first = {});

    const std::vector<std::filesystem::path> &folders() const
    {
        return folders_;
    }

    /// The folder of package @p name, or nothing.
    std::optional<std::filesystem::path> findPackage(const std::string &name) const;

    /// Resolves @p uri as named by the file @p referrer: `package://NAME/rest` through the package path,
    /// `file:///abs` and `file://rel`, absolute paths, and relative paths against @p referrer's folder.
    /// Does not check that the file exists (the reader of the file says what is wrong with it).
    /// @param what who names the URI, for the message ("link 'panda_link0' <collision> mesh").
    /// @throws Error naming @p referrer, @p what, the URI and every folder searched, for an unknown package,
    ///         an unsupported scheme or an empty path.
    std::filesystem::path resolve(const std::string &uri, const std::filesystem::path &referrer,
                                  const std::string &what) const;

private:
    struct Index;
    std::vector<std::filesystem::path> folders_;
    std::shared_ptr<Index> index_;
};

}  // namespace pathlab::core
