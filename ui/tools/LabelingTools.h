#pragma once
// Hand-labeling in the window, over the one open session: the selection and the tools
// that make it (rectangle, lasso and brush through core/select's SelectionTool, a 3-D box),
// the hand labels with their undo history and proposals (core/labels' HandLabeling), what
// the labeling view shows (hide labeled, one class, one robot or frame), saving, import,
// export, the autosave and the offer to recover it. The viewer feeds it the pointer over
// the 3-D view and the selection camera; the Labels panel calls its edits; no GL here.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/labels/HandLabeling.h"
#include "core/labels/LabelAgreement.h"
#include "core/labels/LabelingClock.h"
#include "core/labels/LabelConfusion.h"
#include "core/labels/LabelReview.h"
#include "core/labels/ViewFilter.h"
#include "core/model/Session.h"
#include "core/select/Camera.h"
#include "core/select/Selection.h"
#include "core/select/SelectionTool.h"
#include "io/LabelAutosave.h"
#include "ui/state/AppState.h"
#include "ui/state/LogBook.h"
#include "ui/colour/ColourModes.h"
#include "ui/tools/LabelFiles.h"
#include "ui/tools/ViewTool.h"

namespace ghostlab::ui {

/// The pointer over the 3-D view in one frame (window pixels).
struct ViewPointer {
  float x = 0, y = 0;
  bool leftDown = false;
  bool overView = false;  // inside the view and not over a panel
  bool shift = false, ctrl = false;
  float wheel = 0;        // notches this frame
  bool escape = false;    // Escape pressed (cancels a gesture)
};

/// What changed since the viewer last asked (it recolours / recomputes what is drawn).
struct LabelingChanges {
  bool colours = false;  // selection, labels or proposals changed
  bool shown = false;    // the labeling view's shown points changed
  bool labels = false;   // the hand labels changed (counts)
};

/// The question the window puts to the user about labels, if any.
enum class LabelPrompt { None, Recover, UnsavedBeforeLeaving };

class LabelingTools {
 public:
  struct Options {
    std::filesystem::path scratchDir = ".";      // labels of simulated teams
    std::chrono::milliseconds autosaveInterval{60000};
    /// A zero byte a point, made (and touched) on a job thread: the empty selection's
    /// memory (36.8 MB of page faults cost the UI thread 95-120 ms). Used when it has one
    /// byte a point and the state selects no point; else the selection makes its own.
    std::vector<std::uint8_t> blankSelection;
    std::string annotator;  // recorded in the labels' sidecar (io/LabelSidecar.h)
  };
  /// `session` outlives this. Reads saved labels beside a non-directory source, takes the
  /// selection from `state` (points and box) and looks for a recovery file to offer.
  LabelingTools(Session& session, std::string source, Options options, const AppState& state, LogBook& log);
  ~LabelingTools();

  // --- tools ------------------------------------------------------------------------
  /// Feeds the frame's pointer to the active tool. True when the tool used it (the camera
  /// must not move with it): a gesture, or the wheel sizing the brush.
  bool pointer(const ViewPointer& p, const select::Camera& camera, AppState& state);
  /// The outline to draw (rectangle corners, lasso vertices, the brush centre), with the
  /// tool it belongs to; empty when none.
  const select::ScreenPolygon& outline() const { return outline_; }
  ViewTool outlineTool() const { return outlineTool_; }
  float brushRadius() const { return brushRadius_; }
  /// The box being dragged by the box tool (world), if any.
  const std::optional<Eigen::AlignedBox3f>& boxDraft() const { return boxDraft_; }
  /// The box last selected with (drawn until the selection is cleared).
  const std::optional<Eigen::AlignedBox3f>& lastBox() const { return lastBox_; }
  /// The box the Labels tab's "3-D box" fields edit: this session's own, set to the last
  /// box whenever one selects, the user's to edit in between.
  Eigen::AlignedBox3f& boxFields() { return boxFields_; }

  // --- the selection ----------------------------------------------------------------
  const select::Selection& selection() const { return selection_; }
  void selectInBox(const Eigen::AlignedBox3f& box, select::SelectMode mode, AppState& state);
  void invertSelection(AppState& state);
  void clearSelection(AppState& state);
  /// Grows the selection to connected shown points within `radius` m; returns the count added.
  std::size_t growSelection(float radius, AppState& state);

  // --- labels -----------------------------------------------------------------------
  bool assign(LabelCode code);
  bool undo();
  bool redo();
  /// Proposals from a filter's keep mask; confirm them at the selection (or everywhere).
  void propose(const Mask& keep);
  bool confirmProposals(bool selectionOnly);
  void clearProposals();
  const labels::HandLabeling& labeling() const { return *labeling_; }
  bool modified() const { return labeling_->modified(); }
  std::size_t robotCount() const { return session_.robots.size(); }
  const LabelClasses& classes() const { return session_.classes(); }

  // --- who and how long (the sidecar written beside saved and exported labels) --------
  /// An input event at time t (seconds on the window's clock): labeling time counts.
  void noteInput(double t) { clock_.input(t); }
  /// Seconds of labeling, those of the saved labels' sidecar included.
  double labelingSeconds() const { return clock_.seconds(); }
  const std::string& annotator() const { return options_.annotator; }

  // --- the labeling view ------------------------------------------------------------
  const labels::ViewFilter& viewFilter() const { return filter_; }
  /// Replaces the view filter (an invalid robot or frame is refused with a log message).
  void setViewFilter(const labels::ViewFilter& f);
  /// Removes from `drawn` (fused indices) the points the view filter hides, and remembers
  /// the result as the points the tools may select.
  void restrictDrawn(std::vector<std::uint32_t>& drawn);
  /// restrictDrawn for a view drawing every point under a view filter showing everything
  /// (viewFilter().showsEverything()), without the list.
  void restrictDrawnToEveryPoint();
  /// Paints the selection highlight, and proposed labels apart from confirmed ones when
  /// `handLabelColours` (the "labels" colour mode), into the scene's colours (RGBA, 4 a
  /// point).
  void paint(std::vector<std::uint8_t>& rgba, bool handLabelColours) const;
  /// Points proposed (no hand label yet) by class: static, ghost.
  std::size_t proposedStatic() const { return proposedStatic_; }
  std::size_t proposedGhosts() const { return proposedGhosts_; }

  // --- files ------------------------------------------------------------------------
  const LabelPaths& paths() const { return paths_; }
  /// Where exports go by default: beside the session (its home), else the working folder.
  std::string exportStem() const { return paths_.home.empty() ? std::string("ghostlab") : paths_.home.string(); }
  /// The import/export path the Labels tab edits: this session's own, starting as
  /// exportStem() + ".labels.label".
  std::string& exchangePath() { return exchangePath_; }

  // --- agreement (the Labels tab's table) ---------------------------------------------
  struct Agreement {
    std::string other;                            // the file compared with
    labels::PairAgreement pair;                   // the hand labels (A) against it (B)
    std::optional<labels::PairAgreement> handTruth, otherTruth;  // each against the truth
    std::size_t disputed = 0;
    std::uint64_t labelsRevision = 0;             // the hand labels' revision it was computed on
  };
  /// Compares the hand labels with another labeler's file (read with the session's classes);
  /// false, with the reason logged, when it cannot be read or has another point count.
  bool compareWith(const std::filesystem::path& file);
  const std::optional<Agreement>& agreement() const { return agreement_; }
  /// False once the hand labels have changed (an edit, an undo, an import) since the
  /// comparison: the Labels tab then says its figures are out of date.
  bool agreementCurrent() const { return agreement_ && agreement_->labelsRevision == labeling_->revision(); }
  std::string& comparePath() { return comparePath_; }
  // --- review (ui/tools/LabelingReview.cpp) -------------------------------------------
  /// Opens the review of a merged file (`ghostlab labels merge --policy review`): its labels
  /// become the hand labels (one undoable edit), its sidecar's review gives the disputed
  /// points and the cluster it was at, and the camera goes there. While a review is open,
  /// Save writes the merged file and its sidecar (settled points, current cluster). False,
  /// with the reason logged, for a file with no review in its sidecar.
  bool openReview(const std::filesystem::path& merged);
  /// Reviews labeler A's file against B's, merged as --policy review does; Save writes
  /// `merged` (.label or .pcd) and its sidecar.
  bool openReview(const std::filesystem::path& a, const std::filesystem::path& b, const std::filesystem::path& merged);
  /// Leaves the review (the labels stay as they are).
  void closeReview();
  const labels::LabelReview* review() const { return review_.get(); }
  const std::filesystem::path& reviewFile() const { return reviewFile_; }
  /// One cluster forward or back; the camera frames it.
  bool reviewStep(int delta);
  /// The current cluster's points take labeler s's labels (0 = A) or `code`: one undoable
  /// edit; the review moves on to the next cluster not settled.
  bool reviewTakeSource(std::size_t s);
  bool reviewTakeClass(LabelCode code);
  /// What the disputed points show: -1 the labels under review, s labeler s's labels. The
  /// toggle cycles -1, 0, 1, ... and back.
  int reviewShown() const { return reviewShown_; }
  void reviewToggleShown();
  /// "cluster 12 of 87, 93 % of disputed points settled" (empty without a review).
  std::string reviewProgress() const;
  /// The box the camera is to frame (the review moved to a cluster), handed out once.
  std::optional<Eigen::AlignedBox3f> takeFocus();
  /// The Labels tab's review fields.
  std::string& reviewPath() { return reviewPath_; }
  std::string& reviewPathA() { return reviewPathA_; }
  std::string& reviewPathB() { return reviewPathB_; }
  /// Disputed points closer than this (m) are one cluster: the next review started uses it
  /// (5 cm suits a stereo cloud; a laser's sparser points want more). A review resumed from
  /// its file keeps the radius it was started with (labels::ReviewState::radius).
  float& reviewRadius() { return reviewRadius_; }

  /// Saves the hand labels (atomically), or the review's merged file while a review is
  /// open; false with a logged error when it failed.
  bool save();
  bool importLabels(const std::filesystem::path& file);
  bool exportLabels(const std::filesystem::path& file);
  /// Autosaves when due (from the UI loop; the write runs in the background).
  void tick(io::LabelAutosave::Clock::time_point now);
  /// When the autosave is next due (unsaved labels not written yet), else none.
  std::optional<io::LabelAutosave::Clock::time_point> autosaveDue() const;
  /// Waits for an autosave in flight.
  void waitForAutosave();
  /// Null when the source has no place for labels (a simulated team without a labels dir).
  io::LabelAutosave* autosave() { return autosave_.get(); }

  // --- prompts ----------------------------------------------------------------------
  LabelPrompt prompt() const;
  const std::optional<io::RecoveryOffer>& recoveryOffer() const { return offer_; }
  /// Takes the offered labels (one undoable edit); decline removes the recovery file.
  bool acceptRecovery();
  void declineRecovery();
  /// Leaving (quit, open another source) is fine: nothing unsaved, or the user said so.
  bool mayLeave() const { return !modified() || leaveApproved_; }
  /// Asks before leaving; `resume` is what to do once answered ("quit" or a source to open).
  void askBeforeLeaving(std::string resume) { leaving_ = std::move(resume); }
  const std::optional<std::string>& leaving() const { return leaving_; }
  /// The answer: leave without saving (true) or stay (false). Returns what to resume.
  std::optional<std::string> answerLeaving(bool leave);

  LabelingChanges takeChanges();
  /// Adds the selection and the proposals to a legend (shown over the view).
  void extendLegend(Legend& legend, bool handLabelColours) const;
  /// Hand labels against the simulator's truth, when the session has both (recomputed
  /// after each label edit).
  const std::optional<labels::LabelConfusion>& confusion() const { return confusion_; }

 private:
  /// A live session grows: the selection follows (new points unselected).
  void fitToCloud();
  void selectionChanged(AppState& state);
  void labelsChanged();
  void recountProposals();
  void updateConfusion();
  select::PointSet pointSet() const;
  select::SelectionTool& toolFor(select::ToolKind kind);
  /// Starts the review of `merged` labels with `state` (openReview's common part).
  bool startReview(const LabelLayer& merged, labels::ReviewState state, const std::filesystem::path& file,
                   std::int64_t created);
  bool saveReview();
  /// After a review's decision: the labels changed, on to the next cluster not settled.
  bool reviewDecided(labels::LabelChange change);
  void focusCluster();
  /// Paints the review's view (the cluster under review bright, the rest dimmed; the
  /// disputed points in the shown labeler's colours).
  void paintReview(std::vector<std::uint8_t>& rgba) const;

  Session& session_;
  std::string source_;
  /// The sidecar of `labelFile`: the annotator, the first and this save, labelingSeconds().
  void writeSidecar(const std::filesystem::path& labelFile);

  Options options_;
  labels::LabelingClock clock_;
  std::int64_t created_ = 0;  // the saved labels' first save (their sidecar's), 0 for none
  LogBook& log_;
  LabelPaths paths_;
  std::string exchangePath_;
  std::string comparePath_;
  std::optional<Agreement> agreement_;
  std::unique_ptr<labels::HandLabeling> labeling_;
  std::unique_ptr<io::LabelAutosave> autosave_;
  select::Selection selection_;
  labels::ViewFilter filter_;
  Mask shown_;            // 1 = drawn and shown by the filter (empty = every point)
  std::vector<select::SelectionTool> tools_;  // rectangle, lasso, brush
  ViewTool active_ = ViewTool::Orbit;
  bool gesture_ = false;  // a press over the view started a gesture
  Eigen::Vector2f boxStart_ = Eigen::Vector2f::Zero();
  std::optional<Eigen::AlignedBox3f> boxDraft_, lastBox_;
  Eigen::AlignedBox3f boxFields_{Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1)};
  std::optional<Eigen::AlignedBox3f> bounds_;  // the cloud's, for the box tool (a live cloud grows)
  std::size_t boundsPoints_ = 0;
  select::ScreenPolygon outline_;
  ViewTool outlineTool_ = ViewTool::Orbit;
  float brushRadius_ = 20;
  std::size_t proposedStatic_ = 0, proposedGhosts_ = 0;
  std::optional<io::RecoveryOffer> offer_;
  std::optional<std::string> leaving_;
  bool leaveApproved_ = false;
  LabelingChanges changes_;
  std::optional<labels::LabelConfusion> confusion_;
  std::unique_ptr<labels::LabelReview> review_;
  std::filesystem::path reviewFile_;
  std::int64_t reviewCreated_ = 0;
  int reviewShown_ = -1;
  std::optional<Eigen::AlignedBox3f> focus_;
  std::string reviewPath_, reviewPathA_, reviewPathB_;
  float reviewRadius_ = labels::LabelReview::kDefaultRadius;
};

}  // namespace ghostlab::ui
