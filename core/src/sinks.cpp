// The Recorder's polygon records (sinks.hpp) and detail::sink_log.
#include "sinks.hpp"

#include "rasterizer.hpp"

namespace shadestep {

void detail::Recorder::commit_polygon() {
    if (polygon_committed_) return;
    polygon_committed_ = true;
    std::vector<std::uint32_t>& corners = rec_.corner_records();
    std::vector<VertexRecord>& vertices = rec_.vertex_records();
    std::vector<glm::vec3>& positions = rec_.position_records();
    PolygonRecord p;
    p.source_polygon = pending_polygon_.source_polygon;
    p.first_corner = std::uint32_t(corners.size());
    p.first_scanline = std::uint32_t(rec_.scanline_records().size());
    p.corner_count = std::uint8_t(pending_corners_.size());
    p.fan = std::uint8_t(pending_fan_);
    p.vertex_count = std::uint8_t(pending_polygon_.vertex_count);
    p.flags = std::uint8_t((pending_polygon_.zero_area ? PolygonRecord::kZeroArea : 0) |
                           (pending_polygon_.clipped ? PolygonRecord::kClipped : 0) |
                           (pending_polygon_.culled ? PolygonRecord::kCulled : 0) |
                           (pending_polygon_.nonconvex ? PolygonRecord::kNonconvex : 0));
    std::size_t added = sizeof(PolygonRecord) + pending_corners_.size() * sizeof(std::uint32_t);
    for (std::uint32_t v : pending_corners_) {
        const Vertex& mv = mesh_.vertices[v];
        if (slots_) {  // shared: the slot numbers of the counting pass, met in the same order
            const std::uint32_t slot = slots_->vertex_slot[v];
            assert(slot <= vertices.size() && "the recording meets the vertices in the counting pass's order");
            if (slot == vertices.size()) {
                const std::uint32_t pos = slots_->position_slot[mv.position];
                assert(pos <= positions.size());
                if (pos == positions.size()) {
                    positions.push_back(mesh_.positions[mv.position]);
                    added += sizeof(glm::vec3);
                }
                vertices.push_back(VertexRecord{v, pos, mv.normal});
                added += sizeof(VertexRecord);
            }
            corners.push_back(slot);
        } else {  // this polygon's own
            positions.push_back(mesh_.positions[mv.position]);
            vertices.push_back(VertexRecord{v, std::uint32_t(positions.size() - 1), mv.normal});
            corners.push_back(std::uint32_t(vertices.size() - 1));
            added += sizeof(glm::vec3) + sizeof(VertexRecord);
        }
    }
    rec_.polygon_records().push_back(p);
    if (!slots_) {  // not every polygon recorded: its number apart
        rec_.polygon_numbers().push_back(pending_polygon_.polygon);
        added += sizeof(std::uint32_t);
    } else {
        assert(pending_polygon_.polygon == rec_.polygon_records().size() - 1 && "a full recording holds every polygon");
    }
    account(added);
}

detail::SinkLog detail::sink_log(const Scene& scene) {
    SinkLog log;
    Framebuffer fb = make_framebuffer(scene);
    const Prepared prepared = prepare(scene, 1);
    Rasterizer rasterizer(scene, prepared, Band{scene.viewport.y, 1, 0});
    LoggingSink sink{log};
    rasterizer.run(fb, sink, nullptr);
    return log;
}

}  // namespace shadestep
