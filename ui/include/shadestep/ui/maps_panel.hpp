// Maps: one quantity of the model over the whole image (shadestep/term_map.hpp): N.L, N.H,
// (N.H)^ns, the diffuse and specular terms, ka·Ia, the clamp, w4, or the difference of two
// methods, on its colour scale with a labelled colour bar, and the value under the cursor. The
// map is the core's (compute_term_map over the scene on screen), computed off the UI thread; the
// scale and its words are the map figure's (ui/figures/map_figure.hpp).
#pragma once

#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/term_map.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/texture.hpp"

#include <cstdint>
#include <future>
#include <memory>
#include <string>

namespace shadestep::ui {

// What the panel shows (not saved).
struct MapsView {
    MapSpec spec;                 // default (N.H)^ns
    bool hover_valid = false;     // written by the panel: the pixel under the cursor
    int hover_x = 0, hover_y = 0;
};

// The map shown, the one being computed, and its texture (the workspace keeps it between frames).
struct MapsCache {
    std::shared_ptr<const Scene> scene;  // the scene the shown map is of
    MapSpec spec;
    std::shared_ptr<const TermMap> map;  // null: none yet
    std::string error;                   // why the map cannot be made ("" : none)
    struct Pending {
        std::shared_ptr<const Scene> scene;
        MapSpec spec;
        std::future<Result<TermMap>> result;
    };
    std::unique_ptr<Pending> pending;
    Texture texture;
    const TermMap* uploaded = nullptr;
    // Wait for the map being computed (tests, and before the cache goes away).
    void wait();
    ~MapsCache();
    MapsCache() = default;
    MapsCache(MapsCache&&) = default;
    MapsCache& operator=(MapsCache&&) = default;
};

struct MapsData {
    const Snapshot* snapshot = nullptr;
    TextureStore* textures = nullptr;
    Language lang = Language::pt;
    const Concealment* hidden = nullptr;  // an open exercise that hides the map ("hides": ["map"]): a line instead
};

void MapsPanel(const MapsData& data, MapsView* view, MapsCache* cache);

}  // namespace shadestep::ui
