#include "map_figure_cmd.hpp"

#include "export.hpp"
#include "figure_file.hpp"
#include "figures/map_figure.hpp"

#include "shadestep/atomic_file.hpp"
#include "shadestep/scene_io.hpp"
#include "shadestep/term_map.hpp"

#include <iostream>

namespace shadestep::cli {

int run_map_figure(const MapFigureOptions& opt) {
    if (opt.quantity.empty())
        return fail("figure: --kind map needs --quantity (one of " + [] {
            std::string names;
            for (const std::string& n : map_quantity_names()) names += (names.empty() ? "" : ", ") + n;
            return names;
        }() + ")");
    const Result<MapSpec> spec = parse_map_quantity(opt.quantity);
    if (!spec) return fail("figure: --quantity: " + spec.error().reason);
    // The output before anything is computed: a known extension in a writable folder.
    const Result<figure::Format> format = figure::format_from_path(opt.out);
    if (!format) return fail("figure: -o " + opt.out.string() + ": " + format.error().reason);
    const std::filesystem::path folder = opt.out.has_parent_path() ? opt.out.parent_path() : std::filesystem::path(".");
    if (Result<bool> w = io::check_writable_dir(folder); !w) return fail(w.error());
    Result<Scene> scene = load_scene(opt.scene);
    if (!scene) return fail(scene.error());
    if (opt.method) scene->shading.method = *opt.method;
    const Result<TermMap> map = compute_term_map(*scene, *spec);
    if (!map) return fail(InputError{opt.scene.string(), "", "--quantity " + opt.quantity + ": " + map.error().reason});
    fig::MapFigureInput in;
    in.map = &*map;
    in.scene_name = scene->name;
    in.lang = opt.lang;
    in.title = opt.title;
    Result<std::string> bytes = figure::render_figure(*format, opt.size, opt.title.empty() ? scene->name : opt.title,
                                                      [&](fig::Canvas& c) { return fig::draw_map_figure(c, in, opt.size); });
    if (!bytes) return fail(bytes.error());
    if (Result<bool> w = io::write_file_atomic(opt.out, *bytes); !w) return fail(w.error());
    std::cout << "wrote " << opt.out.string() << " (map of " << map_quantity_name(*spec) << ", " << map->covered_count
              << " pixels covered, " << opt.size.width << "x" << opt.size.height << ")\n";
    return 0;
}

}  // namespace shadestep::cli
