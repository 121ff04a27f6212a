#include "ui/render/RenderBackend.h"

#include <stdexcept>

#include "ui/render/EglBackend.h"
#include "ui/render/GlfwWindowBackend.h"
#include "ui/render/OsmesaBackend.h"

namespace ghostlab::ui {

const std::vector<std::string>& backendNames() {
  static const std::vector<std::string> names{"osmesa", "egl", "glfw"};
  return names;
}

std::unique_ptr<RenderBackend> makeBackend(std::string_view name, int width, int height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("render size must be positive, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  if (name == "osmesa") return std::make_unique<OsmesaBackend>(width, height);
  if (name == "egl") return std::make_unique<EglBackend>(width, height);
  if (name == "glfw") return std::make_unique<GlfwWindowBackend>(width, height);
  throw std::invalid_argument("unknown render backend '" + std::string(name) +
                              "' (expected osmesa, egl or glfw)");
}

}  // namespace ghostlab::ui
