// Ghost filters and metrics (issue 3's speed targets) on lap-stereo-large, each beside its
// peer: pcl::CropBox chained over the same six boxes and a plain six-box loop (VFA),
// pcl::VoxelGrid at the same leaf size (frequency), OctoMap's insertPointCloud at the same
// voxel size (occupancy carving), pcl::SACSegmentation at the same iterations and threshold
// (RANSAC), with GhostLab's at 1 and 2 threads.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numeric>
#include <vector>

#include <pcl/filters/crop_box.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "app/bench/BenchData.h"
#include "app/bench/OctoMapPeer.h"
#include "core/filters/BodyFilter.h"
#include "core/filters/DirectionFilter.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/OccupancyFilter.h"
#include "core/filters/PositionFilter.h"
#include "core/filters/VfaFilter.h"
#include "core/filters/VisibilityFilter.h"
#include "core/metrics/PlaneFit.h"

namespace {
using namespace ghostlab;
using benchmark::State;

const pcl::PointCloud<pcl::PointXYZ>::Ptr& pclCloud() {
  static const pcl::PointCloud<pcl::PointXYZ>::Ptr c = [] {
    const FusedCloud& f = bench::stereoLarge().cloud();
    pcl::PointCloud<pcl::PointXYZ>::Ptr p(new pcl::PointCloud<pcl::PointXYZ>);
    p->resize(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) (*p)[i] = pcl::PointXYZ(f.xyz[3 * i], f.xyz[3 * i + 1], f.xyz[3 * i + 2]);
    return p;
  }();
  return c;
}

// The six spotlights of the room (walls, floor, ceiling, 10 cm thick) and one colour block.
std::vector<Eigen::AlignedBox3f> roomBoxes() {
  const Eigen::Vector3f s = bench::stereoLarge().room ? bench::stereoLarge().room->size : Eigen::Vector3f(4, 4, 3.5f);
  const float t = 0.05f;
  using B = Eigen::AlignedBox3f;
  using V = Eigen::Vector3f;
  return {B(V(-t, -t, -t), V(t, s.y() + t, s.z() + t)),           B(V(s.x() - t, -t, -t), V(s.x() + t, s.y() + t, s.z() + t)),
          B(V(-t, -t, -t), V(s.x() + t, t, s.z() + t)),           B(V(-t, s.y() - t, -t), V(s.x() + t, s.y() + t, s.z() + t)),
          B(V(-t, -t, -t), V(s.x() + t, s.y() + t, t)),           B(V(-t, -t, s.z() - t), V(s.x() + t, s.y() + t, s.z() + t))};
}
const std::vector<ColourBlock> kBlocks = {ColourBlock{{150, 0, 0}, {255, 80, 80}}};

void setPoints(State& st, std::size_t n) {
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
}

void BM_VfaOurs(State& st) {
  auto cap = bench::threads(int(st.range(0)));
  const FusedCloud& c = bench::stereoLarge().cloud();
  const auto boxes = roomBoxes();
  Mask keep(c.size());
  for (auto _ : st) {
    VfaFilter::apply(c.xyz.data(), c.rgb.data(), c.size(), boxes, kBlocks, keep.data());
    benchmark::DoNotOptimize(keep.data());
  }
  setPoints(st, c.size());
}
BENCHMARK(BM_VfaOurs)->Name("filters/vfa/ghostlab")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VfaPlainLoop(State& st) {
  const FusedCloud& c = bench::stereoLarge().cloud();
  const auto boxes = roomBoxes();
  Mask keep(c.size());
  for (auto _ : st) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Eigen::Vector3f p = c.point(i);
      bool in = false;
      for (const auto& b : boxes) in = in || b.contains(p);
      const Rgb8 col{c.rgb[3 * i], c.rgb[3 * i + 1], c.rgb[3 * i + 2]};
      keep[i] = in && !kBlocks[0].contains(col);
    }
    benchmark::DoNotOptimize(keep.data());
  }
  setPoints(st, c.size());
}
BENCHMARK(BM_VfaPlainLoop)->Name("filters/vfa/peer:plain-loop")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VfaCropBox(State& st) {
  const auto& cloud = pclCloud();
  const auto boxes = roomBoxes();
  std::vector<std::uint8_t> in(cloud->size());
  for (auto _ : st) {
    std::fill(in.begin(), in.end(), 0);
    for (const auto& b : boxes) {
      pcl::CropBox<pcl::PointXYZ> crop;
      crop.setInputCloud(cloud);
      crop.setMin(Eigen::Vector4f(b.min().x(), b.min().y(), b.min().z(), 1));
      crop.setMax(Eigen::Vector4f(b.max().x(), b.max().y(), b.max().z(), 1));
      pcl::Indices idx;
      crop.filter(idx);
      for (auto i : idx) in[std::size_t(i)] = 1;
    }
    benchmark::DoNotOptimize(in.data());
  }
  setPoints(st, cloud->size());
}
BENCHMARK(BM_VfaCropBox)->Name("filters/vfa/peer:pcl-cropbox-chain")->Unit(benchmark::kMillisecond)->UseRealTime();

template <class F>
void runFilter(State& st, const F& filter) {
  auto cap = bench::threads(int(st.range(0)));
  const Session& s = bench::stereoLarge();
  for (auto _ : st) {
    Mask m = filter.run(s);
    benchmark::DoNotOptimize(m.data());
  }
  setPoints(st, s.pointCount());
}

void BM_Frequency(State& st) { runFilter(st, FrequencyFilter({0.05f, 0.5f})); }
BENCHMARK(BM_Frequency)->Name("filters/frequency/ghostlab")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FrequencyVoxelGrid(State& st) {
  const auto& cloud = pclCloud();
  for (auto _ : st) {
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(cloud);
    vg.setLeafSize(0.05f, 0.05f, 0.05f);
    pcl::PointCloud<pcl::PointXYZ> out;
    vg.filter(out);
    benchmark::DoNotOptimize(out.data());
  }
  setPoints(st, cloud->size());
}
BENCHMARK(BM_FrequencyVoxelGrid)->Name("filters/frequency/peer:pcl-voxelgrid")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Visibility(State& st) {
  VisibilityFilter f;
  f.params.resolution = 0.05f;
  runFilter(st, f);
}
BENCHMARK(BM_Visibility)->Name("filters/visibility/ghostlab")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Position(State& st) { runFilter(st, PositionFilter()); }
BENCHMARK(BM_Position)->Name("filters/position/ghostlab")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_Direction(State& st) { runFilter(st, DirectionFilter()); }
BENCHMARK(BM_Direction)->Name("filters/direction/ghostlab")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_Body(State& st) { runFilter(st, BodyFilter()); }
BENCHMARK(BM_Body)->Name("filters/body/ghostlab")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Plain(State& st) {
  const FusedCloud& c = bench::stereoLarge().cloud();
  for (auto _ : st) {
    float s = 0;
    for (std::size_t i = 0; i < c.xyz.size(); i += 3) s += c.xyz[i + 2];
    benchmark::DoNotOptimize(s);
  }
  setPoints(st, c.size());
}
BENCHMARK(BM_Plain)->Name("filters/plain-pass/peer:sum-z")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Occupancy(State& st) { runFilter(st, OccupancyFilter()); }
BENCHMARK(BM_Occupancy)->Name("filters/occupancy/ghostlab")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OccupancyOctoMap(State& st) {
  // OctoMap at 0.14 M points/s would take ~16 s on the whole cloud: the first frames up to
  // 150 K points, reported as points per second.
  const Session& s = bench::stereoLarge();
  std::size_t points = 0;
  for (auto _ : st) {
    std::size_t size = 0;
    points = bench::insertIntoOctoMap(s, 0.05, 150000, size);
    benchmark::DoNotOptimize(size);
  }
  setPoints(st, points);
}
BENCHMARK(BM_OccupancyOctoMap)->Name("filters/occupancy/peer:octomap-insertPointCloud")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

PlaneFitParams ransacParams() {
  PlaneFitParams p;
  p.iterations = 1000;
  p.threshold = 0.01f;
  p.seed = 1;
  return p;
}

void BM_Ransac(State& st) {
  auto cap = bench::threads(int(st.range(0)));
  const FusedCloud& c = bench::stereoLarge().cloud();
  for (auto _ : st) {
    PlaneFitResult r = fitPlane(c.xyz.data(), c.size(), nullptr, ransacParams());
    benchmark::DoNotOptimize(r);
  }
  setPoints(st, c.size());
}
BENCHMARK(BM_Ransac)->Name("metrics/ransac-plane/ghostlab")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RansacPcl(State& st) {
  const auto& cloud = pclCloud();
  pcl::ModelCoefficients coef;
  for (auto _ : st) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setMaxIterations(1000);
    seg.setDistanceThreshold(0.01);
    seg.setProbability(1.0);  // no early stop: the full 1000 iterations, as ours
    seg.setOptimizeCoefficients(true);
    seg.setInputCloud(cloud);
    pcl::PointIndices inl;
    seg.segment(inl, coef);
    benchmark::DoNotOptimize(inl.indices.data());
  }
  setPoints(st, cloud->size());
  // Same plane? Normal angle and offset between PCL's and ours (refined), both normals up.
  const FusedCloud& c = bench::stereoLarge().cloud();
  const PlaneFitResult ours = fitPlane(c.xyz.data(), c.size(), nullptr, ransacParams());
  if (coef.values.size() == 4) {
    Eigen::Vector3f n(coef.values[0], coef.values[1], coef.values[2]);
    float d = -coef.values[3];
    const float len = n.norm();
    n /= len;
    d /= len;
    if (n.dot(ours.refined.normal) < 0) {
      n = -n;
      d = -d;
    }
    st.counters["normal_diff_deg"] = std::acos(std::min(1.0f, n.dot(ours.refined.normal))) * 180.0 / M_PI;
    st.counters["offset_diff_mm"] = 1000.0 * std::abs(d - ours.refined.offset);
  }
}
BENCHMARK(BM_RansacPcl)->Name("metrics/ransac-plane/peer:pcl-SACSegmentation")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
