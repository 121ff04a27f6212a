#include "ui/app/ImGuiLayer.h"

#include <algorithm>
#include <cfloat>
#include <stdexcept>

#include <imgui.h>
#include <backends/imgui_impl_opengl2.h>
#include <backends/imgui_impl_opengl3.h>

#include "ui/render/RenderBackend.h"

namespace ghostlab::ui {

struct ImGuiLayer::Impl {
  RenderBackend* backend = nullptr;
  ImGuiContext* context = nullptr;
  ImGuiRenderer renderer = ImGuiRenderer::OpenGL3;
  std::vector<InputEvent> held;  // releases held back to the next frame
  bool keyDown[input::kKeyCount] = {};
  double lastX = -1, lastY = -1;
};

ImGuiLayer::ImGuiLayer(RenderBackend& backend) : impl_(std::make_unique<Impl>()) {
  impl_->backend = &backend;
  IMGUI_CHECKVERSION();
  impl_->context = ImGui::CreateContext();
  ImGui::SetCurrentContext(impl_->context);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout comes from AppState, not from imgui.ini
  io.LogFilename = nullptr;
  io.BackendPlatformName = "ghostlab-input-events";
  if (backend.hasWindow()) io.BackendFlags |= ImGuiBackendFlags_HasMouseCursors;  // render() hands them on
  const int map[][2] = {{ImGuiKey_Tab, input::kTab},          {ImGuiKey_LeftArrow, input::kLeftArrow},
                        {ImGuiKey_RightArrow, input::kRightArrow}, {ImGuiKey_UpArrow, input::kUpArrow},
                        {ImGuiKey_DownArrow, input::kDownArrow}, {ImGuiKey_PageUp, input::kPageUp},
                        {ImGuiKey_PageDown, input::kPageDown},   {ImGuiKey_Home, input::kHome},
                        {ImGuiKey_End, input::kEnd},             {ImGuiKey_Insert, input::kInsert},
                        {ImGuiKey_Delete, input::kDelete},       {ImGuiKey_Backspace, input::kBackspace},
                        {ImGuiKey_Space, input::kSpace},         {ImGuiKey_Enter, input::kEnter},
                        {ImGuiKey_Escape, input::kEscape},       {ImGuiKey_KeyPadEnter, input::kKpEnter},
                        {ImGuiKey_A, 'A'}, {ImGuiKey_C, 'C'}, {ImGuiKey_V, 'V'},
                        {ImGuiKey_X, 'X'}, {ImGuiKey_Y, 'Y'}, {ImGuiKey_Z, 'Z'}};
  for (const auto& m : map) io.KeyMap[m[0]] = m[1];
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  // Opaque windows: a floating one (Help, the file browser) over a panel would otherwise
  // show the panel's text through its 6 % (the overlays on the view set their own alpha).
  style.Colors[ImGuiCol_WindowBg].w = 1.0f;
  style.FrameRounding = 2;

  backend.makeCurrent();
  impl_->renderer = backend.imguiRenderer();
  const bool ok = impl_->renderer == ImGuiRenderer::OpenGL2 ? ImGui_ImplOpenGL2_Init()
                                                            : ImGui_ImplOpenGL3_Init(backend.glslVersion());
  if (!ok) {
    ImGui::DestroyContext(impl_->context);
    throw std::runtime_error(std::string("ImGui: the OpenGL renderer could not start on backend ") + backend.name());
  }
}

ImGuiLayer::~ImGuiLayer() {
  ImGui::SetCurrentContext(impl_->context);
  impl_->backend->makeCurrent();
  if (impl_->renderer == ImGuiRenderer::OpenGL2) ImGui_ImplOpenGL2_Shutdown();
  else ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(impl_->context);
}

void ImGuiLayer::beginFrame(const std::vector<InputEvent>& events, int width, int height, double dt) {
  ImGui::SetCurrentContext(impl_->context);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = float(std::clamp(dt, 1e-4, 1.0));

  PointerState& p = pointer_;
  p.dx = p.dy = p.wheel = 0;
  p.keysPressed.clear();
  std::vector<InputEvent> queue;
  queue.swap(impl_->held);
  queue.insert(queue.end(), events.begin(), events.end());
  // ImGui 1.86 sees one mouse state a frame: once a button changed, later mouse events of
  // the frame wait for the next one (a click then a move must not become a click elsewhere).
  bool buttonChanged = false;
  for (auto& e : queue) {
    if (buttonChanged && (e.kind == InputKind::MouseMove || e.kind == InputKind::MouseButton)) {
      impl_->held.push_back(e);
      continue;
    }
    switch (e.kind) {
      case InputKind::MouseMove:
        if (impl_->lastX >= 0) {
          p.dx += e.x - impl_->lastX;
          p.dy += e.y - impl_->lastY;
        }
        impl_->lastX = p.x = e.x;
        impl_->lastY = p.y = e.y;
        io.MousePos = ImVec2(float(e.x), float(e.y));
        break;
      case InputKind::MouseButton:
        if (e.code < 0 || e.code > 4) break;
        io.MouseDown[e.code] = e.action == input::kPress;
        if (e.code < 3) p.down[e.code] = e.action == input::kPress;
        p.mods = e.mods;
        buttonChanged = true;
        break;
      case InputKind::Scroll:
        io.MouseWheel += float(e.y);
        io.MouseWheelH += float(e.x);
        p.wheel += e.y;
        break;
      case InputKind::Key: {
        if (e.code < 0 || e.code >= input::kKeyCount) break;
        const bool down = e.action != input::kRelease;
        io.KeysDown[e.code] = down;
        impl_->keyDown[e.code] = down;
        if (down) p.keysPressed.push_back(e.code);
        const bool* k = impl_->keyDown;
        io.KeyShift = k[input::kLeftShift] || k[input::kRightShift];
        io.KeyCtrl = k[input::kLeftCtrl] || k[input::kRightCtrl];
        io.KeyAlt = k[input::kLeftAlt] || k[input::kRightAlt];
        io.KeySuper = k[input::kLeftSuper] || k[input::kRightSuper];
        p.mods = e.mods;
        break;
      }
      case InputKind::Char:
        if (e.code > 0 && e.code < 0x110000) io.AddInputCharacter(unsigned(e.code));
        break;
      case InputKind::Resize:
      case InputKind::Drop:
        break;  // handled by the viewer
    }
  }
  if (impl_->renderer == ImGuiRenderer::OpenGL2) ImGui_ImplOpenGL2_NewFrame();
  else ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  p.imguiWantsMouse = io.WantCaptureMouse;
  p.imguiWantsKeyboard = io.WantTextInput;  // shortcuts work unless a text field has the keyboard
}

namespace {
PointerShape shapeOf(ImGuiMouseCursor c) {
  switch (c) {
    case ImGuiMouseCursor_TextInput: return PointerShape::Text;
    case ImGuiMouseCursor_ResizeEW: return PointerShape::ResizeHorizontal;
    case ImGuiMouseCursor_ResizeNS: return PointerShape::ResizeVertical;
    case ImGuiMouseCursor_Hand: return PointerShape::Hand;
    default: return PointerShape::Arrow;
  }
}
}  // namespace

void ImGuiLayer::render() {
  ImGui::SetCurrentContext(impl_->context);
  impl_->backend->setPointerShape(shapeOf(ImGui::GetMouseCursor()));
  ImGui::Render();
  if (impl_->renderer == ImGuiRenderer::OpenGL2) ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
  else ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace ghostlab::ui
