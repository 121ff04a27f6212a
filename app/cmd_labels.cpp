// ghostlab labels agree A B [C...] [--truth T] [--session S] [--json]: how far labelers
// agree (per class IoU, Cohen's kappa for two, Fleiss' for more, the confusion matrix, the
// points and frames where they differ, each one's agreement with the truth).
// ghostlab labels merge A B [C...] -o OUT --policy majority|a-wins|review: one label file
// from several; review keeps the disputed points in OUT's sidecar for the review mode.
// Label files are .label (SemanticKITTI) or .pcd (label field), read with --classes.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/CommandRegistry.h"
#include "core/labels/LabelAgreement.h"
#include "core/labels/LabelMerge.h"
#include "io/LabelClassFile.h"
#include "io/LabelExchange.h"
#include "io/LabelFile.h"
#include "io/LabelSidecar.h"
#include "io/SessionSource.h"

namespace ghostlab::app {
namespace {

using json = nlohmann::json;

struct LabelsOptions {
  std::vector<std::string> files;
  std::string truth;
  std::string session;
  std::string classes;
  bool json = false;
  std::size_t listPoints = 20;
  std::string out;
  std::string policy = "majority";
  std::string annotator;
  double clusterRadius = 0;  // merge --policy review: the review's cluster radius (0: the window's, when opened)
};

/// What the commands read: the classes, the label layers (and sidecars), the session and
/// the truth when given.
struct LabelInputs {
  LabelClasses classes = LabelClasses::builtIn();
  std::vector<LabelLayer> layers;
  std::vector<std::optional<io::LabelSidecar>> sidecars;
  std::optional<Session> session;
  std::optional<LabelLayer> truth;
  std::string truthName;
};

LabelInputs readInputs(const LabelsOptions& o) {
  LabelInputs in;
  if (!o.classes.empty()) in.classes = io::readLabelClasses(o.classes);
  if (!o.session.empty()) {
    in.session = io::loadSession(o.session);
    in.session->setClasses(in.classes);
  }
  const std::size_t points = in.session ? in.session->pointCount() : io::labelCountOf(o.files.at(0));
  for (const std::string& f : o.files) {
    in.layers.push_back(io::importLabels(f, points, in.classes));
    if (const std::string note = io::foreignLabelNote(f, in.layers.back()); !note.empty())
      std::fprintf(stderr, "ghostlab: %s\n", note.c_str());
    in.sidecars.push_back(io::readLabelSidecar(f, in.classes));
  }
  if (!o.truth.empty()) {
    in.truth = io::importLabels(o.truth, points, in.classes);
    in.truthName = o.truth;
  } else if (in.session && in.session->hasTruth()) {
    in.truth = in.session->truth();
    in.truthName = o.session + " (truth)";
  }
  return in;
}

std::string className(const LabelClasses& c, LabelCode code) { return c.nameOf(code); }

json pairJson(const labels::PairAgreement& p, const LabelClasses& classes) {
  json iou = json::array();
  for (const labels::ClassIou& c : p.iou)
    iou.push_back({{"class", className(classes, c.code)}, {"id", classes.idOf(c.code).value_or(0)}, {"iou", c.iou},
                   {"in_a", c.inA}, {"in_b", c.inB}, {"both", c.both}});
  json names = json::array();
  for (LabelCode c : p.classes) names.push_back(className(classes, c));
  return {{"points", p.points}, {"agreed", p.agreed}, {"observed", p.observed}, {"expected", p.expected},
          {"kappa", p.kappa}, {"iou", iou}, {"confusion", {{"classes", names}, {"counts", p.confusion}}}};
}

void printPair(const labels::PairAgreement& p, const LabelClasses& classes, const std::string& a, const std::string& b) {
  std::printf("%s vs %s: %llu of %llu points agree (%.2f %%), Cohen's kappa %.4f\n", a.c_str(), b.c_str(),
              static_cast<unsigned long long>(p.agreed), static_cast<unsigned long long>(p.points),
              p.points ? 100.0 * double(p.agreed) / double(p.points) : 100.0, p.kappa);
  std::printf("  %-24s %8s %10s %10s %10s\n", "class", "IoU", "A", "B", "both");
  for (const labels::ClassIou& c : p.iou)
    std::printf("  %-24s %8.4f %10llu %10llu %10llu\n", className(classes, c.code).c_str(), c.iou,
                static_cast<unsigned long long>(c.inA), static_cast<unsigned long long>(c.inB),
                static_cast<unsigned long long>(c.both));
  std::printf("  confusion (rows %s, columns %s):\n  %-24s", a.c_str(), b.c_str(), "");
  for (LabelCode c : p.classes) std::printf(" %12.12s", className(classes, c).c_str());
  std::printf("\n");
  for (std::size_t r = 0; r < p.classes.size(); ++r) {
    std::printf("  %-24s", className(classes, p.classes[r]).c_str());
    for (std::uint64_t n : p.confusion[r]) std::printf(" %12llu", static_cast<unsigned long long>(n));
    std::printf("\n");
  }
}

int runAgree(const LabelsOptions& o) {
  const LabelInputs in = readInputs(o);
  std::vector<const LabelLayer*> layers;
  for (const LabelLayer& l : in.layers) layers.push_back(&l);
  const auto disputed = labels::disputedPoints(layers);
  std::vector<labels::FrameDisputes> frames;
  if (in.session) {
    std::vector<std::size_t> starts;
    for (const Frame& f : in.session->frames()) starts.push_back(f.offset);
    frames = labels::disputesByFrame(disputed, starts);
    std::sort(frames.begin(), frames.end(),
              [](const labels::FrameDisputes& x, const labels::FrameDisputes& y) { return x.points > y.points; });
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < layers.size(); ++i)
    for (std::size_t j = i + 1; j < layers.size(); ++j) pairs.emplace_back(i, j);
  // (A plain value and a flag: GCC 12 at -O3 took an optional's payload for uninitialized.)
  const bool hasFleiss = layers.size() >= 3;
  const labels::GroupAgreement fleiss = hasFleiss ? labels::fleissAgreement(layers) : labels::GroupAgreement{};
  const std::size_t listed = std::min(disputed.size(), o.listPoints);

  if (o.json) {
    json j;
    json labelers = json::array();
    for (std::size_t i = 0; i < o.files.size(); ++i) {
      json l{{"file", o.files[i]}};
      if (in.sidecars[i]) {
        l["annotator"] = in.sidecars[i]->provenance.annotator;
        l["labeling_seconds"] = in.sidecars[i]->provenance.labelingSeconds;
      }
      if (in.truth) {
        const labels::PairAgreement t = labels::agreement(in.layers[i], *in.truth);
        l["truth"] = pairJson(t, in.classes);
      }
      labelers.push_back(std::move(l));
    }
    j["labelers"] = std::move(labelers);
    if (in.truth) j["truth"] = in.truthName;
    json pj = json::array();
    for (const auto& [a, b] : pairs) {
      json one = pairJson(labels::agreement(in.layers[a], in.layers[b]), in.classes);
      one["a"] = o.files[a];
      one["b"] = o.files[b];
      pj.push_back(std::move(one));
    }
    j["pairs"] = std::move(pj);
    if (hasFleiss)
      j["fleiss"] = {{"kappa", fleiss.kappa}, {"observed", fleiss.observed}, {"expected", fleiss.expected},
                     {"unanimous", fleiss.unanimous}};
    j["disputed"] = {{"count", disputed.size()},
                     {"points", std::vector<std::uint32_t>(disputed.begin(), disputed.begin() + std::ptrdiff_t(listed))}};
    if (in.session) {
      json fj = json::array();
      for (const auto& f : frames) fj.push_back({{"frame", f.frame}, {"points", f.points}});
      j["disputed"]["frames"] = std::move(fj);
    }
    std::printf("%s\n", j.dump(2).c_str());
    return kOk;
  }
  for (std::size_t i = 0; i < o.files.size(); ++i) {
    std::printf("%c  %s", char('A' + std::min<std::size_t>(i, 25)), o.files[i].c_str());
    if (in.sidecars[i])
      std::printf("  (%s, %.0f s of labeling)", in.sidecars[i]->provenance.annotator.c_str(),
                  in.sidecars[i]->provenance.labelingSeconds);
    std::printf("\n");
  }
  for (const auto& [a, b] : pairs)
    printPair(labels::agreement(in.layers[a], in.layers[b]), in.classes, std::string(1, char('A' + std::min<std::size_t>(a, 25))),
              std::string(1, char('A' + std::min<std::size_t>(b, 25))));
  if (hasFleiss)
    std::printf("Fleiss' kappa of all %zu: %.4f (%llu points unanimous)\n", layers.size(), fleiss.kappa,
                static_cast<unsigned long long>(fleiss.unanimous));
  std::printf("disputed points: %zu", disputed.size());
  for (std::size_t k = 0; k < listed; ++k) std::printf("%s%u", k ? ", " : " (", disputed[k]);
  std::printf("%s\n", listed ? (listed < disputed.size() ? ", ...)" : ")") : "");
  if (in.session) {
    std::printf("frames with disputed points: %zu", frames.size());
    for (std::size_t k = 0; k < std::min<std::size_t>(frames.size(), 10); ++k)
      std::printf("%s%zu (%llu)", k ? ", " : "; most: ", frames[k].frame, static_cast<unsigned long long>(frames[k].points));
    std::printf("\n");
  }
  if (in.truth) {
    std::printf("against the truth (%s):\n", in.truthName.c_str());
    for (std::size_t i = 0; i < layers.size(); ++i) {
      const labels::PairAgreement t = labels::agreement(in.layers[i], *in.truth);
      std::printf("  %c  kappa %.4f, %.2f %% of points agree\n", char('A' + std::min<std::size_t>(i, 25)), t.kappa,
                  100.0 * t.observed);
    }
  }
  return kOk;
}

std::string defaultAnnotator() {
  const char* u = std::getenv("USER");
  return u && *u ? u : "";
}

int runMerge(const LabelsOptions& o) {
  labels::MergePolicy policy;
  if (!labels::parseMergePolicy(o.policy, policy)) {
    std::fprintf(stderr, "ghostlab labels merge: --policy %s: expected majority, a-wins or review\n", o.policy.c_str());
    return kBadInput;
  }
  if (o.clusterRadius != 0 && (policy != labels::MergePolicy::Review || !(o.clusterRadius > 0 && o.clusterRadius <= 100))) {
    std::fprintf(stderr, "ghostlab labels merge: --cluster-radius %g: %s\n", o.clusterRadius,
                 policy != labels::MergePolicy::Review ? "only --policy review makes clusters" : "expected metres above 0, at most 100");
    return kBadInput;
  }
  io::labelFormatOf(o.out);  // refuses another extension before any work
  const LabelInputs in = readInputs(o);
  std::vector<const LabelLayer*> layers;
  for (const LabelLayer& l : in.layers) layers.push_back(&l);
  const labels::MergeResult r = labels::mergeLabels(layers, policy, o.files);
  if (io::labelFormatOf(o.out) == io::LabelFileFormat::Pcd) {
    if (!in.session) {
      std::fprintf(stderr, "ghostlab labels merge: a .pcd output needs --session (its points' x y z)\n");
      return kBadInput;
    }
    io::exportLabelsPcd(o.out, in.session->cloud(), r.merged, in.classes);
  } else {
    io::writeLabelFile(o.out, r.merged, in.classes);
  }
  io::LabelSidecar sc;
  const auto now = std::int64_t(std::chrono::duration_cast<std::chrono::seconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count());
  sc.provenance.annotator = o.annotator.empty() ? defaultAnnotator() : o.annotator;
  sc.provenance.created = sc.provenance.saved = now;
  sc.provenance.tool = std::string("ghostlab labels merge --policy ") + labels::toString(policy);
  sc.review = r.review;
  if (sc.review) sc.review->radius = float(o.clusterRadius);
  io::writeLabelSidecar(o.out, sc, in.classes);
  std::printf("merged %zu label files (%s): %llu points agree, %llu disputed, %llu decided by the policy", o.files.size(),
              labels::toString(policy), static_cast<unsigned long long>(r.agreed),
              static_cast<unsigned long long>(r.disputed), static_cast<unsigned long long>(r.decided));
  if (r.review) std::printf(", %zu left to review", r.review->points.size());
  std::printf("\nwrote %s and %s\n", o.out.c_str(), io::sidecarOf(o.out).string().c_str());
  return kOk;
}

const RegisterCommand reg("labels", 45, [](CLI::App& parent) -> std::function<int()> {
  auto o = std::make_shared<LabelsOptions>();
  CLI::App* sub = parent.add_subcommand("labels", "Compare and merge label files made by several labelers");
  sub->require_subcommand(1);
  CLI::App* agree = sub->add_subcommand("agree", "Agreement of two or more label files: IoU, kappa, confusion, disputes");
  agree->add_option("files", o->files, "Label files (.label or .pcd), two or more")->required()->expected(2, -1);
  agree->add_option("--truth", o->truth, "Ground-truth label file to score each labeler against (default: the session's truth)");
  agree->add_option("--session", o->session, "The labels' session: frames of the disputed points, its truth");
  agree->add_option("--classes", o->classes, "Label class file (default: the built-in classes)");
  agree->add_option("--list", o->listPoints, "How many disputed points to list")->capture_default_str();
  agree->add_flag("--json", o->json, "Machine-readable output");
  CLI::App* merge = sub->add_subcommand("merge", "One label file from several (majority, a-wins, or review)");
  merge->add_option("files", o->files, "Label files (.label or .pcd), two or more, A first")->required()->expected(2, -1);
  merge->add_option("-o,--output", o->out, "The merged label file (.label; .pcd with --session)")->required();
  merge->add_option("--policy", o->policy, "majority, a-wins or review")->capture_default_str();
  merge->add_option("--session", o->session, "The labels' session (needed for a .pcd output)");
  merge->add_option("--classes", o->classes, "Label class file (default: the built-in classes)");
  merge->add_option("--annotator", o->annotator, "Who merged (default: $USER), recorded in the sidecar");
  merge->add_option("--cluster-radius", o->clusterRadius,
                    "--policy review: disputed points closer than this (m) are one cluster, kept in the sidecar "
                    "(default: the review window's radius when the review is first opened)");
  return [o, agree, merge]() -> int {
    if (agree->parsed()) return runAgree(*o);
    if (merge->parsed()) return runMerge(*o);
    return kBadInput;
  };
});

}  // namespace
}  // namespace ghostlab::app
