#pragma once
// HDF5 1.10.8 trusts the bytes of a global heap collection, where variable-length strings (o4a's and
// h5py's attributes) live: a corrupt collection makes H5Aread overrun a buffer (SEGV in H5HG_read) or
// loop for good. Before such a read, this checks the collection with plain file reads, walking it
// the way HDF5 will, so that a damaged file is an InputError rather than a signal.
#include <hdf5.h>

#include <string>

namespace o4a::detail {

// `attribute` is an open scalar attribute of a variable-length string type in `file` (on disk at
// `path`); `field` names it in errors. Throws InputError when the heap object the string points
// to is not a well-formed one of the string's length.
void CheckVariableStringHeap(hid_t file, hid_t attribute, const std::string& path, const std::string& field);

}  // namespace o4a::detail
