#include "io/LabelSidecar.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "TempDir.h"

namespace ghostlab::io {
namespace label_sidecar_test {

std::string errorOf(const std::string& text) {
  try {
    parseLabelSidecar(text, "h.label.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(LabelSidecar, RoundTripsProvenanceAndReview) {
  test::TempDir d;
  LabelSidecar sc;
  sc.provenance = {"alice", 1766273000, 1766276600, 812.5, "ghostlab 0.1.0"};
  writeLabelSidecar(d / "hand.label", sc);
  EXPECT_TRUE(std::filesystem::is_regular_file(d / "hand.label.json"));
  EXPECT_EQ(readLabelSidecar(d / "hand.label"), sc);
  // Sensor noise (code 243) is written as its id 255 and read back as the code.
  sc.review = labels::ReviewState{{"a.label", "b.label"}, {3, 9, 40}, {{1, 2, 0}, {2, 1, 243}}, {1, 0, 0}, 1};
  writeLabelSidecar(d / "m.label", sc);
  EXPECT_EQ(readLabelSidecar(d / "m.label"), sc);
  EXPECT_NE(formatLabelSidecar(sc).find("255"), std::string::npos);
  EXPECT_EQ(formatLabelSidecar(sc).find("cluster_radius"), std::string::npos);  // none yet: none written
  EXPECT_FALSE(readLabelSidecar(d / "none.label").has_value());
  // The review's cluster radius, written as 0.2 (not 0.20000000298...), reads back as the same float.
  sc.review->radius = 0.2f;
  EXPECT_NE(formatLabelSidecar(sc).find("\"cluster_radius\": 0.2,"), std::string::npos) << formatLabelSidecar(sc);
  writeLabelSidecar(d / "m.label", sc);
  ASSERT_TRUE(readLabelSidecar(d / "m.label")->review);
  EXPECT_EQ(readLabelSidecar(d / "m.label")->review->radius, 0.2f);
  EXPECT_EQ(readLabelSidecar(d / "m.label"), sc);
}

TEST(LabelSidecar, TimesAreUtcIso) {
  EXPECT_EQ(isoTime(0), "1970-01-01T00:00:00Z");
  EXPECT_EQ(isoTime(1766273000), "2025-12-20T23:23:20Z");
  std::int64_t t = 0;
  EXPECT_TRUE(parseIsoTime("2025-12-20T23:23:20Z", t));
  EXPECT_EQ(t, 1766273000);
  EXPECT_FALSE(parseIsoTime("2025-12-20 23:23:20", t));
  EXPECT_FALSE(parseIsoTime("2025-13-20T23:23:20Z", t));
}

TEST(LabelSidecar, MalformedSidecarsGetOneLineNamingTheKey) {
  const std::string head = R"({"format": "ghostlab-label-sidecar", "version": 1, "annotator": "a",
    "created": "2025-12-20T23:23:20Z", "saved": "2025-12-20T23:23:20Z", "labeling_seconds": 3)";
  EXPECT_EQ(errorOf(head + "}").substr(0, 10), "(accepted)");
  EXPECT_EQ(errorOf(R"({"format": "other"})"), "h.label.json: key 'format' must be \"ghostlab-label-sidecar\"");
  EXPECT_EQ(errorOf(head.substr(0, head.find("\"created\"")) + R"("created": "yesterday"})"),
            "h.label.json: key 'created' must be a time like 2026-12-20T23:40:05Z");
  EXPECT_EQ(errorOf(head + R"(, "review": {"sources": ["a"], "points": [5, 2], "labels": [[1, 1]], "settled": [0, 0], "cluster": 0}})"),
            "h.label.json: key 'review.points' must be ascending, each point once");
  EXPECT_EQ(errorOf(head + R"(, "review": {"sources": ["a"], "points": [1, 2], "labels": [[1]], "settled": [0, 0], "cluster": 0}})"),
            "h.label.json: key 'review.labels[0]' must be an array of 2 ids, one per point");
  EXPECT_EQ(errorOf(head + R"(, "review": {"sources": ["a"], "points": [1], "labels": [[1]], "settled": [2], "cluster": 0}})"),
            "h.label.json: key 'review.settled[0]' is outside 0..1");
  // 2^63 + 5 is no point 5 (it was once masked to 63 bits and read as point 5).
  EXPECT_EQ(errorOf(head + R"(, "review": {"sources": ["a"], "points": [9223372036854775813], "labels": [[1]], "settled": [0], "cluster": 0}})"),
            "h.label.json: key 'review.points[0]' is outside 0..4294967295");
  const std::string review = head + R"(, "review": {"sources": ["a"], "points": [1], "labels": [[1]], "settled": [0], "cluster": 0)";
  EXPECT_EQ(errorOf(review + "}}").substr(0, 10), "(accepted)");
  for (const char* bad : {"0", "-0.05", "1000"})
    EXPECT_EQ(errorOf(review + ", \"cluster_radius\": " + bad + "}}"),
              "h.label.json: key 'review.cluster_radius' must be a radius above 0 and at most 100 m")
        << bad;
  EXPECT_NE(errorOf("{").find("h.label.json: not valid JSON"), std::string::npos);
}

}  // namespace label_sidecar_test
}  // namespace ghostlab::io
