#pragma once
// The HDF5 file a fuzz target hands its reader. Byte-level mutations of an HDF5 file mostly test
// HDF5's own parser, and o4a's datasets carry Fletcher-32 checksums, so mutated data never reaches
// o4a's checks. So the first input byte picks one of two modes:
//   even: the remaining bytes are the file (corrupt headers, truncation, foreign files), unless
//         O4A_FUZZ_HDF5_RAW=0;
//   odd:  the remaining bytes are a list of edits, made with the HDF5 API, to a well-formed file
//         of the reader's format: objects replaced with other types, shapes and values (extreme
//         integers, NaN, empty and oversized shapes), deleted, attributes rewritten, empty groups made.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace o4a::fuzz {

// The names a reader looks at, so edits hit what it reads.
struct H5Vocabulary {
  std::vector<std::string> datasets;
  std::vector<std::pair<std::string, std::string>> attributes;  // object, attribute name
  std::vector<std::string> groups;                              // to create (empty)
};

// Writes the file to read at `out`; `valid` is a well-formed file of the format.
void BuildH5Input(const std::uint8_t* data, std::size_t size, const std::string& valid,
                  const H5Vocabulary& vocab, const std::string& out);

// Aborts (a finding) when an HDF5 object is still open after an input: HDF5 closes what is left at
// exit, and on a corrupt file that close can crash long after the input that left it.
void CheckNothingLeftOpen();

}  // namespace o4a::fuzz
