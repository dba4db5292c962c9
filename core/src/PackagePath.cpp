#include "pathlab/core/PackagePath.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>

#include <tinyxml2.h>

#include "pathlab/core/Error.h"

namespace pathlab::core
{

namespace fs = std::filesystem;

/// Package name -> folder, filled folder by folder on first use (a search reads each package.xml once).
struct PackagePath::Index
{
    std::mutex mutex;
    bool built = false;
    std::map<std::string, fs::path> packages;
};

namespace
{

/// The `<name>` of @p folder's package.xml, or nothing when it has none or it is unreadable.
std::optional<std::string> packageXmlName(const fs::path &folder)
{
    std::error_code ec;
    const fs::path xml = folder / "package.xml";
    if (!fs::is_regular_file(xml, ec) || fs::file_size(xml, ec) > 1024 * 1024)
        return std::nullopt;
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(xml.string().c_str()) != tinyxml2::XML_SUCCESS)
        return std::nullopt;
    const tinyxml2::XMLElement *root = doc.RootElement();
    const tinyxml2::XMLElement *name = root ? root->FirstChildElement("name") : nullptr;
    if (!name || !name->GetText())
        return std::nullopt;
    std::string text = name->GetText();
    const auto begin = text.find_first_not_of(" \t\r\n");
    const auto end = text.find_last_not_of(" \t\r\n");
    return begin == std::string::npos ? std::nullopt : std::optional<std::string>(text.substr(begin, end - begin + 1));
}

/// Registers @p folder as a package when it is one, else searches its subfolders (to @p depth levels).
void crawl(const fs::path &folder, int depth, std::map<std::string, fs::path> &out)
{
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        return;
    if (const std::optional<std::string> name = packageXmlName(folder))
    {
        out.emplace(*name, folder);  // the first one found wins
        out.emplace(folder.filename().string(), folder);
        return;
    }
    out.emplace(folder.filename().string(), folder);  // a folder without package.xml matches by its name
    if (depth == 0)
        return;
    std::vector<fs::path> children;
    for (fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
         it.increment(ec))
        if (it->is_directory(ec) && it->path().filename().string().front() != '.')
            children.push_back(it->path());
    std::sort(children.begin(), children.end());  // deterministic when two packages share a name
    for (const fs::path &child : children)
        crawl(child, depth - 1, out);
}

std::vector<fs::path> splitPath(const char *value)
{
    std::vector<fs::path> out;
    if (!value)
        return out;
    std::stringstream in(value);
    std::string item;
    while (std::getline(in, item, ':'))
        if (!item.empty())
            out.emplace_back(item);
    return out;
}

std::string folderList(const std::vector<fs::path> &folders)
{
    if (folders.empty())
        return "no folders: the scene lists no packages and PATHLAB_PACKAGE_PATH, ROS_PACKAGE_PATH and "
               "AMENT_PREFIX_PATH are unset";
    std::string s;
    for (const fs::path &f : folders)
        s += (s.empty() ? "" : ", ") + f.string();
    return "searched " + s;
}

}  // namespace

PackagePath::PackagePath() : index_(std::make_shared<Index>()) {}

PackagePath::PackagePath(std::vector<fs::path> folders)
  : folders_(std::move(folders)), index_(std::make_shared<Index>())
{
}

PackagePath PackagePath::fromEnvironment(std::vector<fs::path> first)
{
    for (const char *variable : {"PATHLAB_PACKAGE_PATH", "ROS_PACKAGE_PATH"})
        for (fs::path &p : splitPath(std::getenv(variable)))
            first.push_back(std::move(p));
    for (const fs::path &prefix : splitPath(std::getenv("AMENT_PREFIX_PATH")))
        first.push_back(prefix / "share");
    return PackagePath(std::move(first));
}

std::optional<fs::path> PackagePath::findPackage(const std::string &name) const
{
    std::lock_guard<std::mutex> lock(index_->mutex);
    if (!index_->built)
    {
        // Each listed folder in order; a name found in an earlier folder is kept (emplace does not overwrite).
        for (const fs::path &folder : folders_)
        {
            std::map<std::string, fs::path> found;
            crawl(folder, 3, found);
            for (auto &[key, path] : found)
                index_->packages.emplace(key, path);
        }
        index_->built = true;
    }
    if (auto it = index_->packages.find(name); it != index_->packages.end())
        return it->second;
    return std::nullopt;
}

fs::path PackagePath::resolve(const std::string &uri, const fs::path &referrer, const std::string &what) const
{
    auto fail = [&](const std::string &why)
    {
        throw Error(formatLocation(referrer.string(), 0, 0, what, why));
    };
    if (uri.empty())
        fail("empty file name");
    const std::string packageScheme = "package://";
    const std::string fileScheme = "file://";
    if (uri.compare(0, packageScheme.size(), packageScheme) == 0)
    {
        const std::string rest = uri.substr(packageScheme.size());
        const auto slash = rest.find('/');
        const std::string name = rest.substr(0, slash);
        if (name.empty())
            fail("'" + uri + "' names no package");
        const std::optional<fs::path> package = findPackage(name);
        if (!package)
            fail("cannot resolve '" + uri + "': no package '" + name + "' in the package path (" +
                 folderList(folders_) + ")");
        return (slash == std::string::npos ? *package : *package / rest.substr(slash + 1)).lexically_normal();
    }
    fs::path path(uri);
    if (uri.compare(0, fileScheme.size(), fileScheme) == 0)
        path = uri.substr(fileScheme.size());
    else if (const auto colon = uri.find("://"); colon != std::string::npos)
        fail("cannot resolve '" + uri + "': unsupported URI scheme '" + uri.substr(0, colon) +
             "://' (PathLab reads package://, file:// and paths)");
    if (path.empty())
        fail("'" + uri + "' has no path");
    if (path.is_relative())
    {
        std::error_code ec;
        fs::path base = referrer.parent_path();
        if (base.is_relative())
            base = fs::current_path(ec) / base;
        path = base / path;
    }
    return path.lexically_normal();
}

}  // namespace pathlab::core
