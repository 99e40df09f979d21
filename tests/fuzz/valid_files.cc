#include "valid_files.h"

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/dataset.h"
#include "o4a/core/embeddings_file.h"
#include "o4a/core/hdf5_file.h"

namespace o4a::fuzz {

namespace {

ConnectivityGraph SmallGraph() {
  std::vector<GraphEdge> edges;
  for (std::int32_t i = 0; i + 1 < 5; ++i) edges.push_back({i, i + 1, 1.0f, 1, true});
  edges.push_back({4, 0, 2.5f, 2, false});
  return ConnectivityGraph(5, std::move(edges));
}

}  // namespace

void WriteValidDataset(const std::string& path) {
  DatasetWriter writer(path, "sim:\n  image_width: 4\n", 0);
  for (const std::string name : {"a", "b"}) {
    EnvironmentInfo info;
    info.name = name;
    info.map_spec = "apartment";
    info.image_width = 4;
    info.image_height = 2;
    writer.BeginEnvironment(info);
    for (int t = 0; t < 2; ++t) {
      TrajectoryRecord rec;
      for (int k = 0; k < 3; ++k) {
        Image img(4, 2);
        img.rgb[0] = static_cast<std::uint8_t>(k);
        rec.front.push_back(img);
        rec.back.push_back(img);
        rec.actions.push_back(k < 2 ? 1 : kNoAction);
        rec.poses.push_back({0.25 * k, 0.0, 0.0});
      }
      writer.Append(rec);
    }
    writer.EndEnvironment();
  }
  writer.Finish();
}

void WriteValidEmbeddings(const std::string& path) {
  Embeddings e;
  e.num = 6;
  e.dim = 3;
  for (int i = 0; i < 18; ++i) e.values.push_back(0.5f * i);
  e.env_names = {"a", "b"};
  e.env_offsets = {0, 4, 6};
  WriteEmbeddings(e, path, "embed: {}\n");
}

void WriteValidGraphH5(const std::string& path) { WriteGraphH5(SmallGraph(), path, "graph: {}\n"); }

void WriteValidGraphML(const std::string& path) { WriteGraphML(SmallGraph(), path); }

void WriteValidPointsH5(const std::string& path) {
  H5File f = H5File::Create(path);
  f.Write<double>("/pts", {4, 2}, std::vector<double>{0, 0, 1, 0, 1, 1, 0, 1});
  f.Close();
}

}  // namespace o4a::fuzz
