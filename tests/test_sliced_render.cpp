// SlicedRender (core/render.hpp): a render drawn a few polygons at a time (the browser page's
// single-threaded session) gives the same image and the same recording, bit for bit, as one
// render / render_traced, for every slice size; filters and the recording cap as well.
#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"
#include "trace_format.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace {

using namespace shadestep;

std::vector<std::string> scene_files() {
    return {std::string(SHADESTEP_LESSONS) + "/scenes/deck-triangle.json",
            std::string(SHADESTEP_LESSONS) + "/scenes/deck-gaussian-40.json",
            std::string(SHADESTEP_LESSONS) + "/scenes/low-sphere.json",
            std::string(SHADESTEP_TEST_DATA) + "/scenes/good/polygons.json",
            std::string(SHADESTEP_TEST_DATA) + "/scenes/good/obj-quad.json",
            std::string(SHADESTEP_TEST_DATA) + "/scenes/good/full.json"};
}

void expect_same_image(const Framebuffer& a, const Framebuffer& b, const std::string& what) {
    ASSERT_EQ(a.width, b.width) << what;
    ASSERT_EQ(a.height, b.height) << what;
    EXPECT_TRUE(a.color == b.color) << what;
    EXPECT_TRUE(a.depth == b.depth) << what;
}

// Drawn `slice` polygons per advance() until done; counts the calls.
int run_sliced(SlicedRender& r, std::size_t slice) {
    int calls = 0;
    while (!r.done()) {
        r.advance(slice);
        ++calls;
    }
    return calls;
}

TEST(SlicedRender, ImageEqualsOneRenderForEverySliceSize) {
    for (const std::string& file : scene_files()) {
        Result<Scene> scene = load_scene(file);
        ASSERT_TRUE(scene) << scene.error().message();
        const Framebuffer whole = render(*scene);
        const std::size_t n = scene->mesh.polygons.size();
        for (const std::size_t slice : {std::size_t(1), std::size_t(3), std::size_t(7), n / 2 + 1, n + 5}) {
            Framebuffer sliced(3, 2, Rgba8{1, 2, 3, 4});  // another size: resized and cleared
            SlicedRender r(sliced, *scene);
            const int calls = run_sliced(r, slice);
            EXPECT_EQ(calls, std::max(1, int((n + slice - 1) / slice))) << file;
            EXPECT_TRUE(r.result().ok());
            expect_same_image(sliced, whole, file + " slice " + std::to_string(slice));
            // Reused: drawn again into the same memory, it is still the same image.
            SlicedRender again(sliced, *scene);
            run_sliced(again, slice);
            expect_same_image(sliced, whole, file + " again");
        }
    }
}

TEST(SlicedRender, RecordingEqualsOneRenderTraced) {
    for (const std::string& file : scene_files()) {
        Result<Scene> scene = load_scene(file);
        ASSERT_TRUE(scene) << scene.error().message();
        std::vector<TraceFilter> filters(4);
        filters[1].polygon = 0;
        filters[2].row = scene->viewport.y + scene->viewport.height / 2;
        filters[3].row = filters[2].row;
        filters[3].column = scene->viewport.x + scene->viewport.width / 2;
        for (std::size_t f = 0; f < filters.size(); ++f) {
            Result<Traced> whole = render_traced(*scene, filters[f]);
            ASSERT_TRUE(whole) << whole.error().message();
            // The JSON holds every number of the recording; a whole recording of a large image
            // (the Gaussian's 800x800) is compared by its counts and its pixels' explanations.
            const bool small = f > 0 || whole->recording.pixel_count() < 20000;
            const std::string expected = small ? io::trace_to_json(whole->recording, "s") : "";
            // Every slice size on the small scenes; on the Gaussian's 3,200 polygons two sizes (the
            // whole test stays within the sanitizer suite's time).
            const std::vector<std::size_t> slices = scene->mesh.polygons.size() > 500
                                                        ? std::vector<std::size_t>{97, 1000000}
                                                        : std::vector<std::size_t>{1, 5, 1000000};
            for (const std::size_t slice : slices) {
                Traced sliced;
                SlicedRender r(sliced, *scene, filters[f]);
                float last = 0.0f;
                while (!r.done()) {
                    r.advance(slice);
                    EXPECT_GE(r.progress(), last);
                    last = r.progress();
                }
                EXPECT_EQ(r.progress(), 1.0f);
                ASSERT_TRUE(r.result().ok()) << r.result().error().message();
                const std::string what = file + " filter " + std::to_string(f) + " slice " + std::to_string(slice);
                expect_same_image(sliced.image, whole->image, what);
                EXPECT_EQ(sliced.recording.bytes(), whole->recording.bytes()) << what;
                EXPECT_EQ(sliced.recording.step_count(), whole->recording.step_count()) << what;
                if (small) {
                    EXPECT_EQ(io::trace_to_json(sliced.recording, "s"), expected) << what;
                } else {
                    const std::uint32_t n = std::uint32_t(whole->recording.pixel_count());
                    for (std::uint32_t k = 0; k < n; k += 997) {
                        const PixelTrace a = explain_pixel(sliced.recording, k), b = explain_pixel(whole->recording, k);
                        ASSERT_EQ(a.polygon, b.polygon) << what;
                        ASSERT_EQ(a.scanline, b.scanline) << what;
                        ASSERT_EQ(a.sample.x, b.sample.x) << what;
                        ASSERT_EQ(a.sample.y, b.sample.y) << what;
                        ASSERT_EQ(a.sample.t, b.sample.t) << what;
                        ASSERT_EQ(a.sample.depth, b.sample.depth) << what;
                        ASSERT_TRUE(a.sample.rgba == b.sample.rgba) << what;
                    }
                }
            }
        }
    }
}

TEST(SlicedRender, RecordingCapGivesRenderTracedsMessage) {
    Result<Scene> scene = load_scene(std::string(SHADESTEP_LESSONS) + "/scenes/deck-gaussian-40.json");
    ASSERT_TRUE(scene);
    for (const bool everything : {true, false}) {
        TraceFilter filter;
        filter.max_bytes = 4096;
        if (!everything) filter.row = scene->viewport.y + scene->viewport.height / 2;
        Result<Traced> whole = render_traced(*scene, filter);
        ASSERT_FALSE(whole);
        Traced sliced;
        SlicedRender r(sliced, *scene, filter);
        while (!r.done()) r.advance(9);
        ASSERT_FALSE(r.result().ok());
        EXPECT_EQ(r.result().error().message(), whole.error().message());
        EXPECT_TRUE(sliced.recording.pixels.empty());  // emptied, as render_traced_into leaves it
        EXPECT_EQ(sliced.recording.step_count(), 0u);
    }
}

}  // namespace
