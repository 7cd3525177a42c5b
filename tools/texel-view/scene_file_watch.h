#pragma once
// Hot reload of texel-view's scene file: polled (modification time and size, twice a second),
// and on a change loaded anew exactly as at start (loadScene with the command line's --set
// overrides, then checkTechniques), so an edit in an editor shows in the next frames. A file
// that no longer loads is one line in the panel and on stderr; the scene shown stays.
#include "engine/scene/scene.h"

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace texel {

class ViewerPanel;

class SceneFileWatch {
  public:
    // A built-in scene (no file) is never reloaded.
    SceneFileWatch(const Scene& scene, std::vector<std::string> overrides);

    // The reloaded scene when the file changed since the last call, else empty. Its camera is
    // `shown` (the user's orbit) unless the file's camera itself changed. `now`: look at the file
    // now, not at the poll's interval (the script waited at this frame for an edit).
    std::optional<Scene> changed(ViewerPanel& panel, const Camera& shown, bool now = false);
    // The next changed() reads the file whether or not it changed (the panel's reload).
    void force() { last_.reset(), nextPoll_ = {}; }

  private:
    struct Stamp {
        std::filesystem::file_time_type time{};
        uintmax_t size = 0;
        bool operator==(const Stamp&) const = default;
    };
    std::optional<Stamp> stamp() const;

    std::filesystem::path file_;
    std::vector<std::string> overrides_;
    std::optional<Stamp> last_;
    Camera fileCamera_; // the camera the file gave when last loaded
    std::chrono::steady_clock::time_point nextPoll_;
};

} // namespace texel
