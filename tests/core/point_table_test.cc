// Point tables from CSV, .npy and HDF5, and GraphML graphs from o4a and from networkx.
#include "o4a/core/point_table.h"

#include <gtest/gtest.h>

#include <fstream>

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/errors.h"
#include "o4a/core/hdf5_file.h"
#include "test_util.h"

namespace o4a {
namespace {

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(PointTable, ReadsCsvNpyAndHdf5Alike) {
  const std::string dir = test::TempDir();
  PointTable t;
  t.rows = 3;
  t.cols = 2;
  t.values = {1.5, -2, 3, 4.25, 0, 1e-3};
  WritePointTableCsv(t, dir + "/p.csv");
  WritePointTableNpy(t, dir + "/p.npy");
  {
    H5File f = H5File::Create(dir + "/p.h5");
    f.Write<double>("/pts", {3, 2}, t.values);
  }
  for (const std::string spec : {dir + "/p.csv", dir + "/p.npy", dir + "/p.h5:/pts"}) {
    const PointTable r = ReadPointTable(spec);
    EXPECT_EQ(r.rows, 3) << spec;
    EXPECT_EQ(r.cols, 2) << spec;
    for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(r.values[i], t.values[i]) << spec;
  }
}

TEST(PointTable, NumpyWritesWhatWeRead) {
  const std::string dir = test::TempDir();
  const std::string cmd = "/usr/bin/python3 -c \"import numpy as np; np.save('" + dir +
                          "/f.npy', np.arange(12, dtype=np.float32).reshape(4, 3))\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const PointTable r = ReadPointTable(dir + "/f.npy");
  EXPECT_EQ(r.rows, 4);
  EXPECT_EQ(r.cols, 3);
  EXPECT_DOUBLE_EQ(r.at(3, 2), 11.0);
}

TEST(PointTable, BadInputNamesTheFileAndTheProblem) {
  const std::string dir = test::TempDir();
  WriteText(dir + "/ragged.csv", "1,2\n3\n");
  WriteText(dir + "/nan.csv", "1,2\nnan,3\n");
  WriteText(dir + "/header.csv", "x,y\n1,2\n");
  WriteText(dir + "/empty.csv", "\n");
  WriteText(dir + "/bad.npy", "not numpy at all");
  auto message = [](const std::string& spec) {
    try {
      ReadPointTable(spec);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(dir + "/ragged.csv").find("columns"), std::string::npos);
  EXPECT_NE(message(dir + "/nan.csv").find("NaN"), std::string::npos);
  EXPECT_NE(message(dir + "/header.csv").find("not a number"), std::string::npos);
  EXPECT_NE(message(dir + "/empty.csv").find("no points"), std::string::npos);
  EXPECT_NE(message(dir + "/bad.npy").find("bad magic"), std::string::npos);
  // A NUL byte ended the field for strtod: "1\0junk" had read as 1 (found reviewing the CSV reader).
  WriteText(dir + "/nul.csv", std::string("1,2\n3,1\0junk\n", 14));
  EXPECT_NE(message(dir + "/nul.csv").find("not a number"), std::string::npos);
  EXPECT_NE(message(dir + "/missing.csv").find("missing.csv"), std::string::npos);
  EXPECT_NE(message(dir + "/points.xyz").find("unknown point format"), std::string::npos);
}

TEST(GraphML, RoundTripsOurOwnFiles) {
  const std::string dir = test::TempDir();
  const ConnectivityGraph g(4, {{0, 1, 1.5f, 1, true}, {1, 2, 0.5f, 2, true}, {3, 0, 2.25f, 0, false}});
  WriteGraphML(g, dir + "/g.graphml");
  bool has_chain = false;
  const ConnectivityGraph r = ReadGraphML(dir + "/g.graphml", &has_chain);
  EXPECT_TRUE(has_chain);
  ASSERT_EQ(r.num_nodes(), 4);
  ASSERT_EQ(r.num_edges(), 3);
  const auto e = r.Edges();
  EXPECT_EQ(e[2].source, 3);
  EXPECT_EQ(e[2].target, 0);
  EXPECT_FLOAT_EQ(e[2].weight, 2.25f);
  EXPECT_EQ(e[2].action, 0);
  EXPECT_FALSE(e[2].chain);
  EXPECT_TRUE(e[0].chain);
}

TEST(GraphML, ReadsANetworkxGraph) {
  const std::string dir = test::TempDir();
  const std::string cmd =
      "/usr/bin/python3 -c \"import networkx as nx; g = nx.DiGraph(); "
      "[g.add_node(f'v{i}', frame=i) for i in (2, 0, 1)]; "
      "g.add_edge('v0', 'v1', weight=0.7); g.add_edge('v2', 'v0', weight=1.25); "
      "nx.write_graphml(g, '" +
      dir + "/nx.graphml')\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  bool has_chain = true;
  const ConnectivityGraph r = ReadGraphML(dir + "/nx.graphml", &has_chain);
  EXPECT_FALSE(has_chain);
  ASSERT_EQ(r.num_nodes(), 3);
  const auto e = r.Edges();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].source, 0);
  EXPECT_EQ(e[0].target, 1);
  EXPECT_FLOAT_EQ(e[0].weight, 0.7f);
  EXPECT_EQ(e[1].source, 2);
  EXPECT_FLOAT_EQ(e[1].weight, 1.25f);
}

TEST(GraphML, RejectsMalformedFilesClearly) {
  const std::string dir = test::TempDir();
  const std::string head =
      "<graphml><key id=\"w\" for=\"edge\" attr.name=\"weight\"/><graph edgedefault=\"directed\">";
  WriteText(dir + "/unknown.graphml",
            head + "<node id=\"a\"/><edge source=\"a\" target=\"zz\"/></graph></graphml>");
  WriteText(dir + "/truncated.graphml", head + "<node id=\"a\"/><edge source=\"a\"");
  WriteText(dir + "/empty.graphml", head + "</graph></graphml>");
  WriteText(dir + "/nan.graphml", head +
                                      "<node id=\"a\"/><edge source=\"a\" target=\"a\"><data "
                                      "key=\"w\">nan</data></edge></graph></graphml>");
  auto message = [](const std::string& path) {
    try {
      ReadGraphML(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(dir + "/unknown.graphml").find("unknown node id"), std::string::npos);
  EXPECT_NE(message(dir + "/truncated.graphml").find("malformed GraphML"), std::string::npos);
  EXPECT_NE(message(dir + "/empty.graphml").find("no nodes"), std::string::npos);
  EXPECT_NE(message(dir + "/nan.graphml").find("weight"), std::string::npos);
  // strtod alone would read these as 0 and 1.
  WriteText(dir + "/word.graphml", head +
                                       "<node id=\"a\"/><edge source=\"a\" target=\"a\"><data "
                                       "key=\"w\">heavy</data></edge></graph></graphml>");
  WriteText(dir + "/suffix.graphml", head +
                                         "<node id=\"a\"/><edge source=\"a\" target=\"a\"><data "
                                         "key=\"w\">1.0m</data></edge></graph></graphml>");
  EXPECT_NE(message(dir + "/word.graphml").find("weight 'heavy' is not a number"), std::string::npos)
      << message(dir + "/word.graphml");
  EXPECT_NE(message(dir + "/suffix.graphml").find("weight '1.0m' is not a number"), std::string::npos);
  WriteText(dir + "/padded.graphml", head +
                                         "<node id=\"a\"/><edge source=\"a\" target=\"a\"><data "
                                         "key=\"w\"> 2.5 </data></edge></graph></graphml>");
  EXPECT_FLOAT_EQ(ReadGraphML(dir + "/padded.graphml").Edges()[0].weight, 2.5f);
}

// .npy headers whose lengths promise more than the file holds are refused before any allocation
// (tests/fuzz/point_table_fuzz: a 4 GB header length, a shape of 10^30 rows).
TEST(PointTable, NpyLengthsBeyondTheFileAreRefusedBeforeAllocating) {
  const std::string dir = test::TempDir();
  auto write_npy = [&](const std::string& name, const std::string& header_len, const std::string& header,
                       const std::string& data) {
    std::ofstream(dir + "/" + name, std::ios::binary)
        << std::string("\x93NUMPY\x02\x00", 8) << header_len << header << data;
  };
  auto message = [](const std::string& path) {
    try {
      ReadPointTable(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (1000000, 2), }";
  const std::string len = {static_cast<char>(header.size()), 0, 0, 0};
  write_npy("long_header.npy", std::string(4, '\xff'), header, "");
  write_npy("short_data.npy", len, header, std::string(16, '\0'));
  const std::string huge =
      "{'descr': '<f8', 'fortran_order': False, 'shape': (1000000000000000000000000000000, 2), }";
  write_npy("huge_shape.npy", {static_cast<char>(huge.size()), 0, 0, 0}, huge, "");
  EXPECT_NE(message(dir + "/long_header.npy").find("truncated .npy header"), std::string::npos);
  EXPECT_NE(message(dir + "/huge_shape.npy").find("too large"), std::string::npos);
  EXPECT_NE(message(dir + "/short_data.npy").find("needs more data"), std::string::npos);
}

}  // namespace
}  // namespace o4a
