#include "core/model/LabelClasses.h"

#include <algorithm>
#include <stdexcept>

namespace ghostlab {

namespace {
bool isKeyName(const std::string& k) {
  if (k == "backspace") return true;
  return k.size() == 1 && ((k[0] >= '0' && k[0] <= '9') || (k[0] >= 'a' && k[0] <= 'z'));
}

std::string quoted(const std::string& name) { return "class \"" + name + "\""; }

/// The keys a class takes: the ghost class one digit per robot from its key to 9.
std::vector<std::string> keysOf(const LabelClassDef& c) {
  if (c.key.empty()) return {};
  if (c.role != ClassRole::Ghost) return {c.key};
  std::vector<std::string> keys;
  for (char d = c.key[0]; d <= '9'; ++d) keys.push_back(std::string(1, d));
  return keys;
}
}  // namespace

const LabelClasses& LabelClasses::builtIn() {
  static const LabelClasses classes = from({
      {"unknown", ClassRole::Unknown, 0, Rgb8{90, 90, 96}, "backspace"},
      {"static", ClassRole::Static, 1, Rgb8{150, 150, 150}, "0"},
      {"ghost", ClassRole::Ghost, 2, std::nullopt, "1"},
      {"dynamic, not a robot", ClassRole::Other, 254, Rgb8{230, 200, 40}, "d"},
      {"sensor noise", ClassRole::Other, 255, Rgb8{200, 90, 200}, "n"},
  });
  return classes;
}

LabelClasses LabelClasses::from(std::vector<LabelClassDef> classes) {
  LabelClasses out;
  std::vector<int> codeOfId(kMaxId + 1, -1);  // to find two classes with one id
  int others = 0;
  bool seen[3] = {false, false, false};
  std::vector<std::pair<std::string, std::string>> keys;  // key, class
  for (std::size_t i = 0; i < classes.size(); ++i) {
    LabelClassDef& c = classes[i];
    const std::string who = quoted(c.name);
    if (c.name.empty()) throw std::invalid_argument("class " + std::to_string(i + 1) + " has no name");
    for (std::size_t j = 0; j < i; ++j)
      if (classes[j].name == c.name) throw std::invalid_argument("two classes are named \"" + c.name + "\"");
    if (c.role != ClassRole::Other) {
      bool& s = seen[int(c.role)];
      if (s) throw std::invalid_argument(who + ": a second class of this role");
      s = true;
    }
    if (c.role != ClassRole::Ghost && !c.colour) throw std::invalid_argument(who + " has no colour");
    const std::uint32_t span = c.role == ClassRole::Ghost ? std::uint32_t(label::kMaxRobots) : 1u;
    if (c.id > kMaxId || c.id + span - 1 > kMaxId)
      throw std::invalid_argument(who + ": id " + std::to_string(c.id) + " is above " + std::to_string(kMaxId) +
                                  (span > 1 ? " with the ghost class's " + std::to_string(span) + " ids" : std::string()));
    switch (c.role) {
      case ClassRole::Unknown: c.code = label::kUnknown; break;
      case ClassRole::Static: c.code = label::kStatic; break;
      case ClassRole::Ghost: c.code = label::kGhostBase; break;
      case ClassRole::Other:
        if (others == label::kMaxOtherClasses)
          throw std::invalid_argument(who + ": more than " + std::to_string(label::kMaxOtherClasses) +
                                      " classes besides unknown, static and ghost");
        c.code = LabelCode(label::kOtherBase + others++);
        break;
    }
    for (std::uint32_t k = 0; k < span; ++k) {
      int& slot = codeOfId[c.id + k];
      if (slot >= 0) {
        const LabelCode other = LabelCode(slot);
        const auto it = std::find_if(classes.begin(), classes.begin() + std::ptrdiff_t(i), [other](const LabelClassDef& d) {
          return d.code == other || (d.role == ClassRole::Ghost && label::isGhost(other));
        });
        throw std::invalid_argument(who + ": id " + std::to_string(c.id + k) + " is also " +
                                    (it != classes.end() ? quoted(it->name) : std::string("another class")) + "'s" +
                                    (span > 1 ? " (the ghost class takes ids " + std::to_string(c.id) + ".." +
                                                    std::to_string(c.id + span - 1) + ")"
                                              : std::string()));
      }
      slot = int(c.code) + int(k);
    }
    if (!c.key.empty()) {
      if (!isKeyName(c.key))
        throw std::invalid_argument(who + ": key \"" + c.key + "\" is no key (0-9, a-z or backspace)");
      if (c.key == "z" || c.key == "y" || c.key == "s" || c.key == "o" || c.key == "q")
        throw std::invalid_argument(who + ": key \"" + c.key + "\" is taken (Ctrl+" + c.key +
                                    " undoes, redoes, saves, opens or quits)");
      if (c.role == ClassRole::Ghost && !(c.key[0] >= '0' && c.key[0] <= '9' && c.key.size() == 1))
        throw std::invalid_argument(who + ": key \"" + c.key + "\" is no digit (robot r takes the digit key + r)");
      for (const std::string& k : keysOf(c)) {
        for (const auto& kc : keys)
          if (kc.first == k) throw std::invalid_argument(who + ": key \"" + k + "\" is also " + quoted(kc.second) + "'s");
        keys.emplace_back(k, c.name);
      }
    }
  }
  static const char* kRoles[] = {"unknown", "static", "ghost"};
  for (int r = 0; r < 3; ++r)
    if (!seen[r]) throw std::invalid_argument(std::string("no class has the role \"") + kRoles[r] + "\"");
  out.classes_ = std::move(classes);
  return out;
}

const LabelClassDef& LabelClasses::ofRole(ClassRole role) const {
  for (const auto& c : classes_)
    if (c.role == role) return c;
  throw std::logic_error("label classes without a required role");
}

std::vector<const LabelClassDef*> LabelClasses::others() const {
  std::vector<const LabelClassDef*> out;
  for (const auto& c : classes_)
    if (c.role == ClassRole::Other) out.push_back(&c);
  return out;
}

std::optional<LabelCode> LabelClasses::codeOf(std::uint32_t value) const {
  const std::uint32_t id = value & kMaxId;
  for (const auto& c : classes_) {
    if (c.role == ClassRole::Ghost) {
      if (id >= c.id && id - c.id < std::uint32_t(label::kMaxRobots)) return LabelCode(c.code + (id - c.id));
    } else if (id == c.id) {
      return c.code;
    }
  }
  return std::nullopt;
}

const LabelClassDef* LabelClasses::classOf(LabelCode code) const {
  for (const auto& c : classes_) {
    if (c.role == ClassRole::Ghost ? label::isGhost(code) : c.code == code) return &c;
  }
  return nullptr;
}

std::optional<std::uint32_t> LabelClasses::idOf(LabelCode code) const {
  const LabelClassDef* c = classOf(code);
  if (!c) return std::nullopt;
  return c->role == ClassRole::Ghost ? c->id + std::uint32_t(label::ghostRobot(code)) : c->id;
}

std::string LabelClasses::nameOf(LabelCode code) const {
  const LabelClassDef* c = classOf(code);
  if (!c) return "code " + std::to_string(int(code));
  if (c->role == ClassRole::Ghost) return c->name + " of robot " + std::to_string(label::ghostRobot(code));
  return c->name;
}

std::optional<LabelCode> LabelClasses::codeOfKey(const std::string& key) const {
  for (const auto& c : classes_) {
    const auto keys = keysOf(c);
    for (std::size_t k = 0; k < keys.size(); ++k)
      if (keys[k] == key) return LabelCode(c.code + (c.role == ClassRole::Ghost ? k : 0));
  }
  return std::nullopt;
}

LabelLayer recodeLabels(const LabelLayer& layer, const LabelClasses& from, const LabelClasses& to) {
  // Per code of `from`: its id, and that id's code in `to` (or none).
  std::optional<std::uint32_t> idOf[256];
  std::optional<LabelCode> codeIn[256];
  for (int c = 0; c < 256; ++c) {
    idOf[c] = from.idOf(LabelCode(c));
    if (idOf[c]) codeIn[c] = to.codeOf(*idOf[c]);
  }
  LabelLayer out;
  out.codes.resize(layer.size());
  std::size_t f = 0;  // the next foreign entry of `layer`
  for (std::size_t i = 0; i < layer.size(); ++i) {
    const LabelCode c = layer.codes[i];
    while (f < layer.foreign.size() && layer.foreign[f].point < i) ++f;
    const bool wasForeign = f < layer.foreign.size() && layer.foreign[f].point == i && c == label::kUnknown;
    if (wasForeign) {
      const std::uint32_t value = layer.foreign[f].value;
      const auto code = to.codeOf(value);
      out.codes[i] = code.value_or(label::kUnknown);
      if (!code) out.foreign.push_back({std::uint32_t(i), value});
      continue;
    }
    if (!idOf[c])
      throw std::invalid_argument("point " + std::to_string(i) + " has label code " + std::to_string(int(c)) +
                                  ", which is no class");
    out.codes[i] = codeIn[c].value_or(label::kUnknown);
    if (!codeIn[c]) out.foreign.push_back({std::uint32_t(i), *idOf[c]});
  }
  return out;
}

}  // namespace ghostlab
