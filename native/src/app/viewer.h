// Mirrors web/viewer.ts: the viewer's world (the loaded content, an ambient light and a key
// light), its camera and how it frames the content. valo-native, valo-native-render and the
// web build share it, so all three frame and light a scene as the viewer page does.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>
#include <optional>

#include "render/renderer.h"
#include "scene/camera.h"
#include "scene/node.h"

namespace valo {

struct FixedView {
  glm::dvec3 position;
  glm::dvec3 target;
  double fov;
};

/** `px,py,pz,tx,ty,tz,fov`, as `--camera` and the page's `?camera=` take it. */
std::optional<FixedView> parseCamera(const std::string& text);

class Viewer {
 public:
  Viewer();
  Scene world{"viewer"};
  Camera camera;
  std::optional<FixedView> fixed;

  /**
   * Shows a scene in place of the current one; frames it for a `width` × `height` view. The
   * scene it replaces is dropped, and with `renderer` gives its GPU memory back (as
   * setContent in web/viewer.ts); the context must then be current.
   */
  void setContent(std::unique_ptr<Scene> content, int width, int height, Renderer* renderer = nullptr);
  /** The fixed view if one was given, else a fit of the whole content. */
  void home(int width, int height);
  void setAmbient(double level);
  /** Key light from an azimuth and elevation in degrees. */
  void setKeyLight(double azimuth, double elevation);
  /** The content's own lights on or off (the viewer's ambient and key lights stay). */
  void setFileLights(bool on);
  Node* content() const { return content_; }

 private:
  Node* content_ = nullptr;
  /** The ground the key light's shadows fall on (scene/staging.h). */
  Node* catcher_ = nullptr;
  /** The content's lights, kept while they are switched off. */
  std::vector<std::pair<Node*, Light>> fileLights_;
  bool fileLightsOn_ = true;
  Node* ambient_;
  Node* key_;
};

}  // namespace valo
