#include "afsmc_io/output_folder.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <stdio.h>  // NOLINT(modernize-deprecated-headers): renameat2 (glibc ≥ 2.28)
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <system_error>
#include <vector>

#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace fs = std::filesystem;

namespace {

//! The longest file name (NAME_MAX of Linux file systems).
constexpr std::size_t kNameMax = 255;
constexpr std::string_view kStagingSuffix = "staging";

fs::path beside(const fs::path& target, std::string_view suffix) {
  return target.parent_path() / fmt::format(".{}.{}", target.filename().string(), suffix);
}

[[noreturn]] void fail(const std::string& what, const fs::path& p, int error) {
  throw std::runtime_error(fmt::format("{} {}: {}", what, p.string(), std::strerror(error)));
}

fs::path normalized(const fs::path& target) {
  return target.filename().empty() ? target.parent_path() : target;  // "out/x/" → "out/x"
}

//! Every file under `root` (not the folders), relative, '/'-separated, sorted.
std::vector<std::string> files_under(const fs::path& root) {
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    if (e.is_directory() && !e.is_symlink()) continue;
    files.push_back(fs::relative(e.path(), root).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string manifest_json(const OutputFolder::Options& options,
                          const std::vector<std::string>& files) {
  std::string out = fmt::format(
      "{{\n  \"afsmc_output_folder\": 1,\n  \"command\": {},\n  \"afsmc_version\": {},\n"
      "  \"files\": [\n",
      quoted_string(options.command), quoted_string(AFSMC_VERSION));
  for (std::size_t i = 0; i < files.size(); ++i)
    out += fmt::format("    {}{}\n", quoted_string(files[i]), i + 1 < files.size() ? "," : "");
  out += "  ]\n}\n";
  return out;
}

//! A JSON string as quoted_string writes it (the whole line's content), or nothing.
std::optional<std::string> unquoted(std::string_view s) {
  if (s.size() < 2 || s.front() != '"' || s.back() != '"') return std::nullopt;
  std::string out;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    const char c = s[i];
    if (c == '"') return std::nullopt;
    if (c != '\\') {
      out += c;
      continue;
    }
    if (++i + 1 >= s.size()) return std::nullopt;
    const char e = s[i];
    if (e == '"' || e == '\\' || e == '/') {
      out += e;
    } else if (e == 'u' && i + 4 < s.size() - 1) {
      unsigned code = 0;
      for (int k = 1; k <= 4; ++k) {
        const char h = s[i + static_cast<std::size_t>(k)];
        const int d = std::isxdigit(static_cast<unsigned char>(h)) == 0 ? -1
                      : h <= '9'                                        ? h - '0'
                                 : (std::tolower(h) - 'a' + 10);
        if (d < 0) return std::nullopt;
        code = code * 16 + static_cast<unsigned>(d);
      }
      if (code > 0x7f) return std::nullopt;  // quoted_string escapes control characters only
      out += static_cast<char>(code);
      i += 4;
    } else {
      return std::nullopt;
    }
  }
  return out;
}

//! The files a manifest lists; nothing when `path` is not a manifest that afsmc wrote.
std::optional<std::set<std::string>> manifest_files(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string line;
  if (!std::getline(in, line) || line != "{") return std::nullopt;
  if (!std::getline(in, line) || line != "  \"afsmc_output_folder\": 1,") return std::nullopt;
  while (std::getline(in, line) && line != "  \"files\": [") {
  }
  if (!in) return std::nullopt;
  std::set<std::string> files;
  while (std::getline(in, line)) {
    if (line == "  ]") return files;
    std::string_view entry(line);
    if (!entry.starts_with("    ")) return std::nullopt;
    entry.remove_prefix(4);
    if (entry.ends_with(',')) entry.remove_suffix(1);
    std::optional<std::string> name = unquoted(entry);
    if (!name) return std::nullopt;
    files.insert(std::move(*name));
  }
  return std::nullopt;
}

//! What in `dir` its manifest does not list (the first `limit` found, sorted; relative paths, a
//! folder as "NAME/" once); all of it when there is no manifest.
std::vector<std::string> foreign_entries(const fs::path& dir, std::size_t limit) {
  const std::optional<std::set<std::string>> listed = manifest_files(dir / kManifestName);
  std::set<std::string> folders;  // the folders the listed files are in
  if (listed)
    for (const std::string& f : *listed)
      for (fs::path p = fs::path(f).parent_path(); !p.empty(); p = p.parent_path())
        folders.insert(p.generic_string());
  std::vector<std::string> foreign;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string rel = fs::relative(it->path(), dir).generic_string();
    const bool folder = it->is_directory() && !it->is_symlink();
    const bool ours = listed && (rel == kManifestName ||
                                 (folder ? folders.contains(rel) : listed->contains(rel)));
    if (ours) continue;
    foreign.push_back(rel + (folder ? "/" : ""));
    if (folder) it.disable_recursion_pending();  // named once, not file by file
    if (foreign.size() >= limit) break;
  }
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

//! Whether `ancestor` is `p` or one of its parents (both absolute and canonical).
bool is_same_or_ancestor(const fs::path& ancestor, const fs::path& p) {
  auto a = ancestor.begin();
  for (auto q = p.begin(); a != ancestor.end() && q != p.end(); ++a, ++q)
    if (*a != *q) return false;
  return a == ancestor.end();
}

}  // namespace

void OutputFolder::check_replaceable(const fs::path& target_path, bool force) {
  const fs::path target = normalized(target_path);
  if (target.empty())
    throw OutputFolderRefused("--out: an empty path is not a folder one can write outputs into");
  std::error_code ec;
  const fs::path where = fs::weakly_canonical(fs::absolute(target, ec), ec);
  const fs::path cwd = fs::canonical(fs::current_path(ec), ec);
  if (!ec && is_same_or_ancestor(where, cwd))
    throw OutputFolderRefused(fmt::format(
        "--out {}: is the working folder{} ({}): afsmc writes its outputs into a folder of "
        "their own and would replace everything in it; name a new folder, e.g. --out out/x",
        target.string(), where == cwd ? "" : "'s parent", where.string()));
  if (target.filename() == "." || target.filename() == "..")
    throw OutputFolderRefused(
        fmt::format("--out {}: ends in {}; name the folder itself, e.g. --out out/x",
                    target.string(), target.filename().string()));
  const std::size_t name = target.filename().string().size();
  if (name + kStagingSuffix.size() + 2 > kNameMax)
    throw OutputFolderRefused(fmt::format(
        "--out {}: the folder's name has {} bytes; at most {} (the staging folder .NAME.{} "
        "beside it must fit in {} bytes)",
        target.string(), name, kNameMax - kStagingSuffix.size() - 2, kStagingSuffix, kNameMax));
  const fs::file_status status = fs::symlink_status(target, ec);
  if (!fs::exists(status)) return;
  if (fs::is_symlink(status) && !force)
    throw OutputFolderRefused(
        fmt::format("{}: is a symbolic link, which afsmc would replace by a folder; nothing was "
                    "written. Name another --out, or add --force to replace the link",
                    target.string()));
  if (!fs::is_symlink(status) && !fs::is_directory(status))
    throw OutputFolderRefused(fmt::format("{}: exists and is not a folder", target.string()));
  if (force || fs::is_symlink(status)) return;
  const std::vector<std::string> foreign = foreign_entries(target, 1000);
  if (foreign.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < std::min<std::size_t>(foreign.size(), 3); ++i)
    list += (list.empty() ? "" : ", ") + foreign[i];
  if (foreign.size() > 3) list += ", …";
  throw OutputFolderRefused(fmt::format(
      "{}: holds files afsmc did not write ({}); it replaces only its own output folders "
      "(those with the {} it wrote) and empty ones, so nothing was written. Name another "
      "--out, or add --force to replace the folder and everything in it",
      target.string(), list, kManifestName));
}

fs::path OutputFolder::staging_for(const fs::path& target) {
  return beside(normalized(target), kStagingSuffix);
}

OutputFolder::OutputFolder(const fs::path& target, Options options)
    : target_(normalized(target)), options_(std::move(options)) {
  check_replaceable(target_, options_.force);  // before anything is created
  std::error_code ec;
  const fs::path parent = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  fs::create_directories(parent, ec);
  if (ec) fail("cannot create the output folder's parent", parent, ec.value());
  lock_ = beside(target_, "lock");
  staging_ = staging_for(target_);
  lock_fd_ = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (lock_fd_ < 0) {
    if (errno == ELOOP)
      throw OutputFolderRefused(fmt::format(
          "{}: the lock beside the output folder is a symbolic link; remove it (afsmc creates "
          "its lock itself)",
          lock_.string()));
    fail("cannot create the lock", lock_, errno);
  }
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (error == EWOULDBLOCK)
      throw OutputFolderBusy(
          fmt::format("{}: another afsmc process is writing this output folder (lock {})",
                      target_.string(), lock_.string()));
    fail("cannot lock", lock_, error);
  }
  // What a killed process left: nobody else can be writing it now.
  fs::remove_all(staging_, ec);
  fs::remove_all(beside(target_, "old"), ec);
  fs::create_directory(staging_, ec);
  if (ec) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    fail("cannot create the staging folder", staging_, ec.value());
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!published_) fs::remove_all(staging_, ec);
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock; the lock file stays (harmless)
}

void OutputFolder::publish() {
  {
    const fs::path manifest = staging_ / kManifestName;
    std::vector<std::string> files = files_under(staging_);
    files.emplace_back(kManifestName);
    std::sort(files.begin(), files.end());
    std::ofstream out(manifest, std::ios::binary);
    out << manifest_json(options_, files);
    out.close();
    if (!out) fail("cannot write", manifest, errno);
  }
  // Under the lock, again: files may have been put into the target while the run flew.
  check_replaceable(target_, options_.force);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(target_, ec))) {
    // Atomic: the target is never absent nor half-written; the old outputs land in staging.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      published_ = true;
      fs::remove_all(staging_, ec);  // the previous outputs
      return;
    }
    if (errno != EINVAL && errno != ENOSYS)
      fail("cannot put the new outputs in place of", target_, errno);
    // A file system without the exchange: move the old outputs aside first (a killed process
    // leaves them as .NAME.old, which the next one removes).
    const fs::path old = beside(target_, "old");
    fs::remove_all(old, ec);
    if (::rename(target_.c_str(), old.c_str()) != 0) fail("cannot move aside", target_, errno);
    if (::rename(staging_.c_str(), target_.c_str()) != 0) fail("cannot publish", target_, errno);
    published_ = true;
    fs::remove_all(old, ec);
    return;
  }
  if (::rename(staging_.c_str(), target_.c_str()) != 0) fail("cannot publish", target_, errno);
  published_ = true;
}

std::string safe_folder_name(std::string_view name, std::string_view fallback) {
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    out += (c == '/' || c == '\\' || u < 0x20 || u == 0x7f) ? '_' : c;
  }
  // No hidden names, no "." or "..".
  for (char& c : out) {
    if (c != '.') break;
    c = '_';
  }
  if (out.size() > kMaxFolderName) {  // cut before a UTF-8 continuation byte, never inside one
    std::size_t n = kMaxFolderName;
    while (n > 0 && (static_cast<unsigned char>(out[n]) & 0xC0U) == 0x80U)
      --n;
    out.resize(n);
  }
  if (out.empty())
    return fallback.empty() ? std::string("scenario") : safe_folder_name(fallback, "");
  return out;
}

}  // namespace afsmc::io
