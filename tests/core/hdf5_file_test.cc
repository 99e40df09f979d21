// H5File on files o4a did not write: attributes and shapes the header declares are checked before
// o4a reads into memory sized by them (both found by the tests/fuzz HDF5 targets).
#include "o4a/core/hdf5_file.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <fstream>

#include "o4a/core/embeddings_file.h"
#include "o4a/core/errors.h"
#include "o4a/core/text_file.h"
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

// A chunked dataset declared 10^9 x 4 doubles with no chunk written: a 2 kB file whose reading
// would have allocated 32 GB.
// An output HDF5 cannot be written for the file system's reasons: IoError (exit 4), not bad input.
TEST(H5File, AFileThatCannotBeCreatedIsAnIoErrorNamingIt) {
  const std::string path = test::TempDir() + "/no_such_dir/out.h5";
  try {
    H5File::Create(path);
    FAIL() << "created a file in a missing folder";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), path);
  }
}

TEST(H5File, AShapeFarBeyondTheStoredBytesIsAnInputError) {
  const std::string path = test::TempDir() + "/declared.h5";
  {
    H5File f = H5File::Create(path);
    f.Write<double>("/small", {2, 2}, std::vector<double>{1, 2, 3, 4});
    f.Close();
  }
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hsize_t dims[2] = {1000000000, 4}, chunk[2] = {16, 4};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 2, chunk);
  H5Dclose(H5Dcreate2(file, "/huge", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT));
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(file);
  const H5File f = H5File::OpenRead(path);
  EXPECT_EQ(f.Shape("/small"), (std::vector<std::int64_t>{2, 2}));
  try {
    f.Read<double>("/huge", nullptr);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/huge");
    EXPECT_NE(std::string(e.what()).find("never completely written"), std::string::npos) << e.what();
  }
}

// [3.5e9, 3.5e9, 0] holds nothing, but the element count had overflowed int64 on the way (UBSan
// in graph_h5_fuzz): it reads as empty.
TEST(H5File, AnEmptyShapeWithHugeDimensionsReadsAsEmpty) {
  const std::string path = test::TempDir() + "/empty.h5";
  {
    H5File f = H5File::Create(path);
    f.Close();
  }
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hsize_t dims[3] = {3500000000, 3500000000, 0};
  const hid_t space = H5Screate_simple(3, dims, nullptr);
  H5Dclose(H5Dcreate2(file, "/empty", H5T_NATIVE_FLOAT, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Sclose(space);
  H5Fclose(file);
  std::vector<std::int64_t> shape;
  EXPECT_TRUE(H5File::OpenRead(path).Read<float>("/empty", &shape).empty());
  EXPECT_EQ(shape, (std::vector<std::int64_t>{3500000000, 3500000000, 0}));
}

// HDF5 1.10.8 walks a global heap collection as stored: a flipped size made H5Aread of a
// variable-length string loop for good or read past its buffer (embeddings_fuzz). Every flip of
// the collection's header and first object, and of the text itself, now reads the text or is an
// InputError naming the attribute.
TEST(H5File, ACorruptGlobalHeapIsAnInputErrorNotACrash) {
  const std::string path = test::TempDir() + "/heap.h5";
  const std::string text = "format: o4a.embeddings, with a long enough text";
  {
    H5File f = H5File::Create(path);
    f.WriteAttribute("/", "config", text);
    f.WriteAttribute("/", "empty", std::string());
    f.Close();
  }
  EXPECT_EQ(H5File::OpenRead(path).ReadStringAttribute("/", "config"), text);
  EXPECT_EQ(H5File::OpenRead(path).ReadStringAttribute("/", "empty"), "");
  const std::string original = ReadTextFile(path, "test file");
  const std::size_t heap = original.find("GCOL");
  ASSERT_NE(heap, std::string::npos);
  const std::size_t text_at = original.find(text);
  ASSERT_NE(text_at, std::string::npos);
  std::vector<std::size_t> offsets;
  for (std::size_t i = heap; i < heap + 48; ++i) offsets.push_back(i);
  for (std::size_t i = text_at; i < text_at + 8; ++i) offsets.push_back(i);
  int refused = 0;
  for (const std::size_t at : offsets) {
    for (const unsigned char mask : {0x01, 0x80, 0xff}) {
      std::string bytes = original;
      bytes[at] = static_cast<char>(bytes[at] ^ mask);
      std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
      try {
        const std::string read = H5File::OpenRead(path).ReadStringAttribute("/", "config");
        if (at >= text_at) EXPECT_NE(read, text);  // a flipped character reads as flipped
      } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "/@config") << "byte " << at - heap;
        ++refused;
      }
    }
  }
  EXPECT_GT(refused, 20);  // the signature, version, sizes and indices
}

// The heap check walks collections as HDF5 does for every address and length size a file may
// declare: HDF5 pads both headers to 8 bytes, so 2- and 4-byte lengths shift where objects start.
TEST(H5File, StringsReadBackWhateverTheFileAddressAndLengthSizes) {
  const std::string text = "a text in the global heap";
  for (const auto& [address, length] : {std::pair<size_t, size_t>{8, 8}, {8, 4}, {4, 2}, {4, 4}}) {
    const std::string path = test::TempDir() + "/sizes.h5";
    const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    ASSERT_GE(H5Pset_sizes(fcpl, address, length), 0);
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(file, "text", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* value = text.c_str();
    H5Awrite(attr, type, &value);
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(file);
    H5Pclose(fcpl);
    EXPECT_EQ(H5File::OpenRead(path).ReadStringAttribute("/", "text"), text) << address << "/" << length;
  }
}

// o4a writes the 1.10 file format, whose metadata all carry checksums: flipping any one byte of an
// embeddings file gives an InputError naming the file, or the same embeddings, or (the global heap,
// which carries no checksum) other text in a string attribute — never a crash or other numbers.
TEST(H5File, EveryFlippedByteOfAnO4aFileIsRefusedOrLeavesTheNumbers) {
  const std::string path = test::TempDir() + "/flip.h5";
  Embeddings e;
  e.num = 6;
  e.dim = 3;
  for (int i = 0; i < 18; ++i) e.values.push_back(0.25f * static_cast<float>(i) - 1.0f);
  e.env_names = {"apartment", "house"};
  e.env_offsets = {0, 4, 6};
  WriteEmbeddings(e, path, "seed: 3\n");
  const std::string original = ReadTextFile(path, "test file");
  const std::size_t heap = original.find("GCOL");
  ASSERT_NE(heap, std::string::npos);
  int refused = 0, same = 0, other_text = 0, refused_outside_heap = 0;
  test::BytePatcher file(path);
  for (std::size_t at = 0; at < original.size(); ++at) {
    file.Put(static_cast<std::int64_t>(at), static_cast<char>(original[at] ^ 0xff));
    const bool in_heap = at >= heap && at < heap + 4096;
    try {
      const Embeddings read = ReadEmbeddings(path);
      ASSERT_EQ(read.values, e.values) << "byte " << at;
      ASSERT_EQ(read.env_offsets, e.env_offsets) << "byte " << at;
      if (read.env_names == e.env_names) {
        ++same;
      } else {
        EXPECT_TRUE(in_heap) << "byte " << at << " changed a name outside the heap";
        ++other_text;
      }
    } catch (const InputError& error) {
      EXPECT_EQ(error.source(), path);
      ++refused;
      refused_outside_heap += in_heap ? 0 : 1;
    }
    file.Put(static_cast<std::int64_t>(at), original[at]);
  }
  std::printf("%zu bytes: %d refused, %d read the same, %d read other text\n", original.size(), refused, same,
              other_text);
  // Outside the heap, the bytes that read the same are padding, reserved fields and unused space.
  EXPECT_GT(refused_outside_heap, static_cast<int>(original.size() - 4096) / 2);
}

}  // namespace
}  // namespace o4a
