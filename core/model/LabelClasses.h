#pragma once
// The label classes a session's labels use (a class file, io/LabelClassFile.h, or the
// built-in set): each class's name, its id in label files (SemanticKITTI's semantic field,
// the low 16 bits of a `.label` value), its colour and the key that assigns it (pressed with
// Ctrl). Three roles are always there: unknown, static and ghost, the ghost class standing
// for one class per robot (robot r: id + r, drawn in r's colour, keys key..9 for robots
// 0, 1, ...). Further classes ("dynamic, not a robot", "sensor noise") get the label codes
// from label::kOtherBase on, in the order listed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/Labels.h"
#include "core/model/Robot.h"

namespace ghostlab {

enum class ClassRole : std::uint8_t { Unknown, Static, Ghost, Other };

struct LabelClassDef {
  std::string name;
  ClassRole role = ClassRole::Other;
  std::uint32_t id = 0;         // the value in label files; the ghost class: robot 0's
  std::optional<Rgb8> colour;   // none only for the ghost class (each robot's colour)
  std::string key;              // "0".."9", "a".."z" or "backspace"; empty: no key
  LabelCode code = label::kUnknown;  // set by LabelClasses
};

class LabelClasses {
 public:
  /// The largest id a class may have (SemanticKITTI's semantic field is 16 bits).
  static constexpr std::uint32_t kMaxId = 0xFFFF;

  /// unknown 0, static 1, ghost of robot r 2 + r (GhostLab's codes before class files),
  /// "dynamic, not a robot" 254 (SemanticKITTI's moving-person), "sensor noise" 255; the
  /// same as assets/labels/classes.json.
  static const LabelClasses& builtIn();

  /// Checks and numbers `classes`. Throws std::invalid_argument, with a one-line message
  /// naming the class, for: a role other than Other given twice or not at all, two classes
  /// with one name, id (the ghost class takes kMaxRobots ids) or key, an id above kMaxId, a
  /// missing colour, a key that is no key or is taken by another shortcut (Ctrl+Z, Y, S, O, Q),
  /// a ghost key that is no digit, more than label::kMaxOtherClasses further classes.
  static LabelClasses from(std::vector<LabelClassDef> classes);

  const std::vector<LabelClassDef>& classes() const { return classes_; }
  const LabelClassDef& ofRole(ClassRole role) const;
  /// The classes of role Other, in the file's order (codes kOtherBase, kOtherBase + 1, ...).
  std::vector<const LabelClassDef*> others() const;

  /// The label code of a file's value (its low 16 bits), or none when no class has that id.
  std::optional<LabelCode> codeOf(std::uint32_t value) const;
  /// The id a label code is written as, or none for a code of no class.
  std::optional<std::uint32_t> idOf(LabelCode code) const;
  /// The class of a code (the ghost class for every ghost code), or nullptr.
  const LabelClassDef* classOf(LabelCode code) const;
  /// "unknown", "static", "ghost of robot 2", "sensor noise"; "code 250" for none.
  std::string nameOf(LabelCode code) const;
  /// The code a key assigns (key as in LabelClassDef::key), or none.
  std::optional<LabelCode> codeOfKey(const std::string& key) const;

 private:
  std::vector<LabelClassDef> classes_;
};

/// `layer` (codes of `from`) in the codes of `to`: each point takes the class of `to` with
/// the id `from` gives it; a point whose id `to` lacks reads unknown and is kept in
/// LabelLayer::foreign with that id, and a foreign point of `layer` that `to` knows takes its
/// class. Throws std::invalid_argument for a code that is no class of `from`.
LabelLayer recodeLabels(const LabelLayer& layer, const LabelClasses& from, const LabelClasses& to);

}  // namespace ghostlab
