// H5File on files o4a did not write: what the header declares is checked before o4a reads into
// memory sized by it (found by the tests/fuzz HDF5 targets).
#include "o4a/core/hdf5_file.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include "o4a/core/errors.h"
#include "test_util.h"

namespace o4a {
namespace {

// An int32 attribute holding three values where o4a expects one number: HDF5 wrote all three
// into the single int64 o4a read into (a stack overflow).
TEST(H5File, AnArrayAttributeIsNotReadAsOneValue) {
  const std::string path = test::TempDir() + "/array_attr.h5";
  {
    H5File f = H5File::Create(path);
    f.WriteAttribute("/", "num", std::int64_t{7});
    f.Close();
  }
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hsize_t n = 3;
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const std::int32_t values[3] = {1, 2, 3};
  for (const char* name : {"ints", "texts"}) {
    const hid_t type = name[0] == 'i' ? H5Tcopy(H5T_NATIVE_INT32) : H5Tcopy(H5T_C_S1);
    if (name[0] == 't') H5Tset_size(type, 4);
    const hid_t attr = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attr, type, name[0] == 'i' ? static_cast<const void*>(values) : "abcdefghijkl");
    H5Aclose(attr);
    H5Tclose(type);
  }
  H5Sclose(space);
  H5Fclose(file);
  const H5File f = H5File::OpenRead(path);
  EXPECT_EQ(f.ReadIntAttribute("/", "num"), 7);
  EXPECT_THROW(f.ReadIntAttribute("/", "ints"), InputError);
  EXPECT_THROW(f.ReadDoubleAttribute("/", "ints"), InputError);
  EXPECT_THROW(f.ReadStringAttribute("/", "texts"), InputError);
}

}  // namespace
}  // namespace o4a
