#pragma once
// Small well-formed files of each format, written by o4a's own writers: the files HDF5 edits start
// from, and (with the text formats) the seed corpora of tests/fuzz/make_seeds.cc.
#include <string>

namespace o4a::fuzz {

void WriteValidDataset(const std::string& path);     // two environments, two trajectories each
void WriteValidEmbeddings(const std::string& path);  // six rows of 3 over two environments
void WriteValidGraphH5(const std::string& path);     // a chain of five nodes and a closure
void WriteValidGraphML(const std::string& path);     // the same graph as GraphML
void WriteValidPointsH5(const std::string& path);    // dataset /pts, 4 × 2

}  // namespace o4a::fuzz
