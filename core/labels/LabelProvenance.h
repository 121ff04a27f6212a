#pragma once
// Who made a label file and when: kept beside it (io/LabelSidecar.h), so SemanticKITTI
// `.label` files stay as other tools read them.
#include <cstdint>
#include <string>

namespace ghostlab::labels {

struct LabelProvenance {
  std::string annotator;           // --annotator, the config's "annotator", else $USER
  std::int64_t created = 0;        // Unix seconds of the first save
  std::int64_t saved = 0;          // Unix seconds of the last save
  double labelingSeconds = 0;      // LabelingClock: time with input, over every session
  std::string tool;                // "ghostlab 0.1.0", "ghostlab labels merge", ...
  bool operator==(const LabelProvenance&) const = default;
};

}  // namespace ghostlab::labels
