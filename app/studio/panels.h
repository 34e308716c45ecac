// The studio's Dear ImGui panels: the patient, what they wear, colour vision, the view, and the
// optics behind the image. They edit StudioSettings; the session applies them.
#pragma once

#include <string>

#include "app/studio/session.h"

namespace eyesim::studio {

// Text fields and messages the panels keep between frames.
struct PanelState {
    StudioSettings edit;            // what the panels show and change
    bool changed = false;           // set by the panels when `edit` changed this frame
    std::string glassesRx = "-2.00 -0.50 x 180";
    std::string contactsRx = "-2.00";
    bool wearGlasses = false;
    bool wearContacts = false;
    std::string sceneFile;
    std::string error;              // the last InputError, shown in red
    std::string screenshotPath = "eyesim-studio.png";
    bool screenshotRequested = false;
};

// Left-hand control panel.
void drawControls(PanelState& ui, const Session& session);

// The retina image(s): split screen when comparing. Clicking a point fixates it.
// `textures` holds one GL texture per session view.
void drawViews(PanelState& ui, Session& session, const unsigned* textures, float scale);

} // namespace eyesim::studio
