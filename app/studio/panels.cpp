#include "app/studio/panels.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include <imgui.h>

#include "core/error.h"
#include "eye/prescription.h"
#include "scene/builtin.h"

namespace eyesim::studio {
namespace {

bool inputDouble(const char* label, double& value, double step, const char* format) {
    return ImGui::InputDouble(label, &value, step, step * 4.0, format);
}

// Parses an Rx text field into `target`; shows the parse error instead of applying it.
void applyRx(PanelState& ui, const std::string& text, const char* what, std::optional<eye::Prescription>& target) {
    try {
        target = eye::parsePrescription(text, what);
    } catch (const InputError& e) {
        ui.error = e.what();
    }
}

std::string dioptresAndMetres(const eye::PointDistance& p) {
    char buf[96];
    if (const auto m = p.metres()) std::snprintf(buf, sizeof buf, "%.2f D (%.2f m)", p.dioptres, *m);
    else std::snprintf(buf, sizeof buf, "%.2f D (not real: beyond infinity)", p.dioptres);
    return buf;
}

void opticsReadout(const Session& session) {
    if (session.views().empty()) return;
    const eye::EyeState& s = session.views().back().state;
    ImGui::Text("accommodation %.2f D of %.2f D", s.accommodationD, s.amplitudeD);
    ImGui::Text("far point   %s", dioptresAndMetres(eye::farPoint(s)).c_str());
    ImGui::Text("near point  %s", dioptresAndMetres(eye::nearPoint(s)).c_str());
    const eye::Defocus d = eye::defocusAt(s, session.focusM());
    ImGui::Text("at fixation (%.2f m): defocus %+.2f D, blur %.1f'", session.focusM(), d.sphericalD, d.blurArcmin);
    const double arcmin = session.retina().arcminPerPixel();
    ImGui::Text("%.3f' per pixel: a 20/20 letter (5') spans %.1f px", arcmin, 5.0 / arcmin);
    if (5.0 / arcmin < 2.0) ImGui::TextColored(ImVec4(1, 0.6f, 0.2f, 1), "narrow the field to show 20/20 detail");
}

} // namespace

void drawControls(PanelState& ui, const Session& session) {
    StudioSettings& e = ui.edit;
    bool c = false;
    ImGui::Begin("Patient");

    if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (ImGui::BeginCombo("built-in", e.scene.c_str())) {
            for (const auto& info : scene::builtinScenes()) {
                const std::string name = "builtin:" + std::string(info.name);
                if (ImGui::Selectable(name.c_str(), name == e.scene)) {
                    e.scene = name;
                    e.focusM.reset();
                    c = true;
                }
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%.*s", static_cast<int>(info.description.size()), info.description.data());
            }
            ImGui::EndCombo();
        }
        char path[512];
        std::snprintf(path, sizeof path, "%s", ui.sceneFile.c_str());
        if (ImGui::InputText("scene file", path, sizeof path, ImGuiInputTextFlags_EnterReturnsTrue)) {
            ui.sceneFile = path;
            e.scene = ui.sceneFile;
            e.focusM.reset();
            c = true;
        }
    }

    if (ImGui::CollapsingHeader("Refraction and age", ImGuiTreeNodeFlags_DefaultOpen)) {
        eye::Prescription& rx = e.eye.refraction;
        c |= inputDouble("sphere (D)", rx.sphereD, 0.25, "%+.2f");
        c |= inputDouble("cylinder (D)", rx.cylinderD, 0.25, "%+.2f");
        c |= inputDouble("axis (deg, TABO)", rx.axisDeg, 5.0, "%.0f");
        c |= inputDouble("age (years)", e.eye.ageYears, 1.0, "%.0f");
        c |= ImGui::Checkbox("IOL (pseudophakic, no accommodation)", &e.eye.iol);
        c |= inputDouble("pupil (mm)", e.eye.pupil.diameterMm, 0.5, "%.1f");
        double focus = e.focusM.value_or(session.focusM());
        if (inputDouble("fixation (m)", focus, 0.1, "%.2f")) {
            e.focusM = focus;
            c = true;
        }
        ImGui::TextDisabled("click the image to fixate a point");
    }

    if (ImGui::CollapsingHeader("What the eye wears", ImGuiTreeNodeFlags_DefaultOpen)) {
        char buf[128];
        c |= ImGui::Checkbox("glasses", &ui.wearGlasses);
        ImGui::SameLine();
        std::snprintf(buf, sizeof buf, "%s", ui.glassesRx.c_str());
        if (ImGui::InputText("##glasses", buf, sizeof buf)) { ui.glassesRx = buf; c = true; }
        if (ImGui::Button("full correction")) {
            ui.glassesRx = eye::formatPrescription(e.eye.refraction);
            ui.wearGlasses = true;
            c = true;
        }
        c |= ImGui::Checkbox("contacts", &ui.wearContacts);
        ImGui::SameLine();
        std::snprintf(buf, sizeof buf, "%s", ui.contactsRx.c_str());
        if (ImGui::InputText("##contacts", buf, sizeof buf)) { ui.contactsRx = buf; c = true; }
        c |= inputDouble("reading add (D)", e.eye.correction.addD, 0.25, "%+.2f");
        double vertexMm = 1e3 * e.eye.correction.vertexDistanceM;
        if (inputDouble("vertex (mm)", vertexMm, 1.0, "%.0f")) {
            e.eye.correction.vertexDistanceM = 1e-3 * vertexMm;
            c = true;
        }
        c |= ImGui::Checkbox("split screen: without | with correction", &e.compare);
    }

    if (ImGui::CollapsingHeader("Colour vision", ImGuiTreeNodeFlags_DefaultOpen)) {
        const char* types[] = {"none", "protan", "deutan", "tritan", "achromat"};
        int type = static_cast<int>(e.eye.cvdType);
        if (ImGui::Combo("type", &type, types, 5)) { e.eye.cvdType = static_cast<eye::CvdType>(type); c = true; }
        float severity = static_cast<float>(e.eye.cvdSeverity);
        if (ImGui::SliderFloat("severity", &severity, 0.0f, 1.0f, "%.2f")) { e.eye.cvdSeverity = severity; c = true; }
        const char* models[] = {"auto", "machado", "brettel", "vienot"};
        int model = static_cast<int>(e.eye.cvdModel);
        if (ImGui::Combo("model", &model, models, 4)) { e.eye.cvdModel = static_cast<eye::CvdModel>(model); c = true; }
    }

    if (ImGui::CollapsingHeader("View and render")) {
        c |= inputDouble("field of view (deg)", e.fovDeg, 1.0, "%.1f");
        int samples = static_cast<int>(e.samples);
        if (ImGui::SliderInt("pupil samples / frame", &samples, 1, 256)) { e.samples = static_cast<std::uint32_t>(samples); c = true; }
        c |= ImGui::SliderInt("Whitted depth", &e.maxDepth, 0, 8);
        c |= ImGui::SliderInt("frames to accumulate", &e.maxFrames, 1, 1024);
        c |= ImGui::Checkbox("sharp pinhole reference", &e.pinhole);
        float exposure = static_cast<float>(e.exposure);
        if (ImGui::SliderFloat("exposure", &exposure, 0.05f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) { e.exposure = exposure; c = true; }
        c |= ImGui::Checkbox("ACES tone map", &e.toneMap);
    }

    if (ImGui::CollapsingHeader("Optics", ImGuiTreeNodeFlags_DefaultOpen)) opticsReadout(session);

    char shot[512];
    std::snprintf(shot, sizeof shot, "%s", ui.screenshotPath.c_str());
    if (ImGui::InputText("##shot", shot, sizeof shot)) ui.screenshotPath = shot;
    ImGui::SameLine();
    if (ImGui::Button("save screenshot")) ui.screenshotRequested = true;

    if (!ui.error.empty()) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "%s", ui.error.c_str());
    ImGui::End();

    if (c) {
        ui.error.clear();
        e.eye.correction.glasses.reset();
        e.eye.correction.contacts.reset();
        if (ui.wearGlasses) applyRx(ui, ui.glassesRx, "glasses", e.eye.correction.glasses);
        if (ui.wearContacts) applyRx(ui, ui.contactsRx, "contacts", e.eye.correction.contacts);
        ui.changed = ui.error.empty();
    }
}

void drawViews(PanelState& ui, Session& session, const unsigned* textures, float scale) {
    ImGui::Begin("Retina");
    const auto& views = session.views();
    const float w = static_cast<float>(session.retina().widthPx) * scale;
    const float h = static_cast<float>(session.retina().heightPx) * scale;
    for (std::size_t i = 0; i < views.size(); ++i) {
        if (i > 0) ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::Text("%s - frame %d", views[i].title.c_str(), views[i].renderer->framesAccumulated());
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(textures[i])), ImVec2(w, h));
        if (ImGui::IsItemClicked()) {
            const ImVec2 mouse = ImGui::GetMousePos();
            const int x = static_cast<int>((mouse.x - origin.x) / scale);
            const int y = static_cast<int>((mouse.y - origin.y) / scale);
            if (const auto d = session.pickDistanceM(x, y)) {
                ui.edit.focusM = *d;
                ui.changed = true;
            }
        }
        ImGui::EndGroup();
    }
    ImGui::End();
}

} // namespace eyesim::studio
