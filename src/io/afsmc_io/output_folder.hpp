#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace afsmc::io {

//! Another process is writing the same output folder.
class OutputFolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! An output folder written as one unit. The outputs go into a staging folder beside the target
//! (`.NAME.staging`); publish() puts it in the target's place by one rename (an existing target
//! is exchanged atomically with it, then removed), so the target holds one run's complete
//! outputs, or the previous ones, never a mix and never a part. A lock beside the target
//! (`.NAME.lock`, flock) makes a second process on the same target fail at once. What a killed
//! process leaves (a staging folder) is removed by the next one that takes the lock; an object
//! destroyed without publish() removes its staging folder.
class OutputFolder {
 public:
  //! Takes the lock and creates an empty staging folder (and the target's parent). Throws
  //! OutputFolderBusy when another process holds the lock, std::runtime_error naming the path
  //! when it cannot create them.
  explicit OutputFolder(const std::filesystem::path& target);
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

  //! Puts the staging folder in the target's place. Throws std::runtime_error naming the paths
  //! when the rename fails (the staging folder is then removed, the target left as it was).
  void publish();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::filesystem::path lock_;
  int lock_fd_ = -1;
  bool published_ = false;
};

//! A folder name made safe to put under out/: path separators, "..", leading dots and control
//! characters replaced by '_' (so that a scenario's name can never write outside out/); `fallback`
//! when nothing is left.
[[nodiscard]] std::string safe_folder_name(std::string_view name, std::string_view fallback);

}  // namespace afsmc::io
