#include "figures/figures.hpp"

#include "figures/common.hpp"

#include <regex>

namespace shadestep::fig {

Result<FigureSize> parse_figure_size(const std::string& text) {
    if (text == "16:9") return FigureSize{1920, 1080, 0.5};
    if (text == "4:3") return FigureSize{1440, 1080, 0.5};
    if (text == "column") return FigureSize{960, 720, 252.0 / 960.0};  // 3.5 in wide
    if (text == "slide") return FigureSize{960, 540, 0.35, 24};         // 336 x 189 pt, text >= 8.4 pt
    if (text == "inset") return FigureSize{720, 540, 1.0 / 3.0, 24};    // 240 x 180 pt, text >= 8 pt
    if (text == "handout") return FigureSize{1280, 960, 0.35, 24};      // 448 x 336 pt, text >= 8.4 pt
    static const std::regex wxh(R"(^([0-9]{1,5})x([0-9]{1,5})$)");
    std::smatch m;
    if (std::regex_match(text, m, wxh)) {
        const int w = std::stoi(m[1]), h = std::stoi(m[2]);
        if (w >= 320 && h >= 240 && w <= 8192 && h <= 8192) return FigureSize{double(w), double(h), 0.5};
        return InputError{"", "--size", "'" + text + "': each side must be 320..8192 (height at least 240)"};
    }
    return InputError{"", "--size", "'" + text + "': expected slide, inset, column, handout, 16:9, 4:3 or WxH (e.g. 1600x900)"};
}

Result<bool> draw_figure(Canvas& canvas, FigureKind kind, const FigureInput& input, const FigureSize& size) {
    canvas.fill_rect(Rect{0, 0, size.width, size.height}, kPaper);
    RunCanvas runs(canvas, size.min_text());  // "(N·H)^ns" with a real superscript, "I_[l]" a subscript
    Ctx x{runs, input, size, {}};
    switch (kind) {
        case FigureKind::stage: draw_stage(x); break;
        case FigureKind::wireframe: draw_wireframe(x); break;
        case FigureKind::vectors: draw_vectors(x); break;
        case FigureKind::profile: draw_profile(x); break;
        case FigureKind::compare: draw_compare(x); break;
        case FigureKind::mach_ramp: draw_mach_demo(x, false); break;
        case FigureKind::mach_staircase: draw_mach_demo(x, true); break;
    }
    if (!x.error.empty()) return InputError{input.lesson->file, input.lesson->steps.at(input.step).place,
                                            std::string(to_string(kind)) + " figure: " + x.error};
    return true;
}

std::vector<FigureKind> step_figures(const LessonStep& step) {
    if (!step.figures.empty()) return step.figures;
    std::vector<FigureKind> out;
    if (step.show.kind == FocusKind::profile) {
        out.push_back(FigureKind::profile);
        if (step.method == Method::flat) out.push_back(FigureKind::mach_staircase);
        if (step.method == Method::gouraud) out.push_back(FigureKind::mach_ramp);
    } else {
        out.push_back(FigureKind::stage);
        bool vectors = step.method == Method::phong && step.show.kind == FocusKind::pixel;
        for (const char* name : {"{L", "{H", "{N.L", "{N.H", "{V"}) vectors = vectors || step.text.en.find(name) != std::string::npos;
        if (vectors && step.method != Method::color && step.show.kind != FocusKind::none) out.push_back(FigureKind::vectors);
        if (step.panels.profile) out.push_back(FigureKind::profile);
    }
    if (step.panels.compare) out.push_back(FigureKind::compare);
    return out;
}

Lesson single_step_lesson(const Scene& scene, const Focus& focus, Method method) {
    Lesson l;
    l.file = scene.name;
    l.scenes.push_back(scene);
    LessonStep s;
    s.method = method;
    s.show = focus;
    s.place = "";
    l.steps.push_back(s);
    return l;
}

std::vector<std::string> figure_words(Language lang) { return all_words(lang); }

}  // namespace shadestep::fig
