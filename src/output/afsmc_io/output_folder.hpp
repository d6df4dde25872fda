#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace afsmc::io {

//! The target cannot be written without losing something afsmc did not write (exit 2): it holds
//! files of someone else's, it is the working folder or one of its parents, it is a symbolic
//! link, or its name is too long for the staging folder beside it. Nothing was written.
class OutputFolderRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! Another process is writing the same output folder.
class OutputFolderBusy : public OutputFolderRefused {
 public:
  using OutputFolderRefused::OutputFolderRefused;
};

//! The file every published output folder carries: the command that wrote it, afsmc's version
//! and every file written (docs/outputs.md, "Output folders"). A folder is replaced only when it
//! is empty or holds nothing but what its manifest lists.
inline constexpr std::string_view kManifestName = "afsmc-manifest.json";

//! An output folder written as one unit. The outputs go into a staging folder beside the target
//! (`.NAME.staging`); publish() writes the manifest and puts it in the target's place by one
//! rename (an existing target is exchanged atomically with it, then removed), so the target
//! holds one run's complete outputs, or the previous ones, never a mix and never a part. A lock
//! beside the target (`.NAME.lock`, flock) makes a second process on the same target fail at
//! once. What a killed process leaves (a staging folder) is removed by the next one that takes
//! the lock; an object destroyed without publish() removes its staging folder.
//!
//! An existing target is replaced only when it is empty or holds exactly what its manifest
//! lists (an earlier afsmc output), or with `force`; never when it is the working folder or one
//! of its parents, whatever the spelling, force or not.
class OutputFolder {
 public:
  struct Options {
    std::string command;  //!< the command that writes it ("run", "campaign", …), for the manifest
    bool force = false;   //!< replace a target that is not an afsmc output folder
  };

  //! Checks that the target may be replaced (OutputFolderRefused, before anything is created),
  //! then takes the lock and creates an empty staging folder (and the target's parent). Throws
  //! OutputFolderBusy when another process holds the lock, std::runtime_error naming the path
  //! when it cannot create them.
  OutputFolder(const std::filesystem::path& target, Options options);
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  ~OutputFolder();

  //! Where to write the outputs now.
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return staging_; }
  //! The staging folder of `target` (for the processes of one job that write into it while
  //! another one holds the lock).
  [[nodiscard]] static std::filesystem::path staging_for(const std::filesystem::path& target);
  //! Where they will be once published.
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }

  //! Writes the manifest of the staging folder's files and puts the staging folder in the
  //! target's place. Throws OutputFolderRefused when files of someone else's appeared in the
  //! target meanwhile, std::runtime_error naming the paths when the rename fails (the staging
  //! folder is then removed, the target left as it was).
  void publish();

  //! Throws OutputFolderRefused when `target` may not be replaced (see the class); writes nothing.
  static void check_replaceable(const std::filesystem::path& target, bool force);

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::filesystem::path lock_;
  Options options_;
  int lock_fd_ = -1;
  bool published_ = false;
};

//! A folder name made safe to put under out/: path separators, "..", leading dots and control
//! characters replaced by '_' (so that a scenario's name can never write outside out/), at most
//! kMaxFolderName bytes (cut at a character boundary); `fallback` when nothing is left.
[[nodiscard]] std::string safe_folder_name(std::string_view name, std::string_view fallback);

//! The longest name safe_folder_name gives: with ".NAME.staging" beside it, well under the
//! 255 bytes a file name may have.
inline constexpr std::size_t kMaxFolderName = 200;

}  // namespace afsmc::io
