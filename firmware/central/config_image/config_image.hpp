#pragma once
// The configuration image: a plain config struct (every member, found by
// field_walk.hpp) as bytes, so that a build without the YAML readers (the
// aarch64 central controller) gets the configuration the host loaders read
// from robot.yaml and controller.yaml. The host generator (wbc-config-gen)
// encodes; the firmware decodes at start-up, before the loop.
//
// Layout (little-endian):
//   0  'W' 'B' 'C' 'I'     magic
//   4  u32 format version  (kFormatVersion)
//   8  u64 schema hash     FNV-1a of the struct's shape (SchemaOf): the
//                          member count of every struct, the kind and size
//                          of every leaf, array lengths, matrix sizes
//  16  u32 payload bytes
//  20  u32 CRC-32 of the payload (IEEE 802.3, reflected, as zlib's crc32)
//  24  payload: the leaves in declaration order; arithmetic and enum values
//      as their bytes, bool as 0/1, std::string and std::vector as a u32
//      count then the characters / elements, arrays and Eigen matrices
//      element by element (Eigen in its storage order).
//
// A struct that gains, loses or retypes a member changes the schema hash: an
// image generated before is refused with "regenerate" instead of being read
// into the wrong fields (the checked-in image's test fails first). Decode
// checks every length against the bytes left; it does not judge the values
// (the configuration's own checks do: ValidateCanConfig, the controller's
// ConfigOk). Firmware-safe: no exceptions, no RTTI; Decode allocates only
// for std::string / std::vector members (start-up, like the YAML loaders).
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "firmware/central/config_image/field_walk.hpp"

namespace wbc::central::config_image {

inline constexpr std::uint32_t kFormatVersion = 1;
inline constexpr std::size_t kHeaderBytes = 24;

namespace detail {

template <class T>
struct IsStdArray : std::false_type {};
template <class T, std::size_t N>
struct IsStdArray<std::array<T, N>> : std::true_type {};
template <class T>
struct IsStdVector : std::false_type {};
template <class T, class A>
struct IsStdVector<std::vector<T, A>> : std::true_type {};
template <class T>
struct IsEigenMatrix : std::false_type {};
template <class S, int R, int C, int O, int MR, int MC>
struct IsEigenMatrix<Eigen::Matrix<S, R, C, O, MR, MC>> : std::true_type {};

static_assert(sizeof(double) == 8 && sizeof(float) == 4, "IEEE float and double");

/// FNV-1a, 64 bits.
struct Fnv64 {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void Byte(std::uint8_t b) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  void Word(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) Byte(static_cast<std::uint8_t>(v >> (8 * i)));
  }
};

/// Hashes the shape of T; `sample` is a value of T (vectors: their element
/// type's shape comes from a value-initialised element).
template <class T>
void HashShape(const T& sample, Fnv64& fnv) {
  if constexpr (std::is_same_v<T, bool>) {
    fnv.Byte('b');
  } else if constexpr (std::is_enum_v<T>) {
    fnv.Byte('e');
    fnv.Word(sizeof(T));
  } else if constexpr (std::is_floating_point_v<T>) {
    fnv.Byte('f');
    fnv.Word(sizeof(T));
  } else if constexpr (std::is_same_v<T, char>) {
    fnv.Byte('c');  // text: signed on x86-64, unsigned on aarch64, the same bytes
  } else if constexpr (std::is_integral_v<T>) {
    fnv.Byte(std::is_signed_v<T> ? 'i' : 'u');
    fnv.Word(sizeof(T));
  } else if constexpr (std::is_array_v<T>) {
    fnv.Byte('a');
    fnv.Word(std::extent_v<T>);
    HashShape(sample[0], fnv);
  } else if constexpr (IsStdArray<T>::value) {
    fnv.Byte('a');
    fnv.Word(std::tuple_size_v<T>);
    if constexpr (std::tuple_size_v<T> > 0) HashShape(sample[0], fnv);
  } else if constexpr (std::is_same_v<T, std::string>) {
    fnv.Byte('s');
  } else if constexpr (IsStdVector<T>::value) {
    fnv.Byte('v');
    const typename T::value_type element{};
    HashShape(element, fnv);
  } else if constexpr (IsEigenMatrix<T>::value) {
    static_assert(T::RowsAtCompileTime > 0 && T::ColsAtCompileTime > 0, "fixed-size matrices only");
    fnv.Byte('m');
    fnv.Word(static_cast<std::uint64_t>(T::RowsAtCompileTime));
    fnv.Word(static_cast<std::uint64_t>(T::ColsAtCompileTime));
    HashShape(sample(0, 0), fnv);
  } else {
    fnv.Byte('{');
    fnv.Word(FieldCount<T>());
    ForEachField(sample, [&](const auto& member) { HashShape(member, fnv); });
    fnv.Byte('}');
  }
}

inline void PutBytes(std::vector<std::uint8_t>& out, const void* data, std::size_t n) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  out.insert(out.end(), p, p + n);
}
inline void PutU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
inline std::uint32_t GetU32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

template <class T>
void EncodeValue(const T& value, std::vector<std::uint8_t>& out) {
  if constexpr (std::is_same_v<T, bool>) {
    out.push_back(value ? 1 : 0);
  } else if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    PutBytes(out, &value, sizeof(T));
  } else if constexpr (std::is_array_v<T> || IsStdArray<T>::value) {
    for (const auto& element : value) EncodeValue(element, out);
  } else if constexpr (std::is_same_v<T, std::string>) {
    PutU32(out, static_cast<std::uint32_t>(value.size()));
    PutBytes(out, value.data(), value.size());
  } else if constexpr (IsStdVector<T>::value) {
    PutU32(out, static_cast<std::uint32_t>(value.size()));
    for (const auto& element : value) EncodeValue(element, out);
  } else if constexpr (IsEigenMatrix<T>::value) {
    for (Eigen::Index i = 0; i < value.size(); ++i) EncodeValue(value.data()[i], out);
  } else {
    ForEachField(value, [&](const auto& member) { EncodeValue(member, out); });
  }
}

/// Reads from [p, end); on the first problem sets `error` and stops reading.
struct Reader {
  const std::uint8_t* p;
  const std::uint8_t* end;
  const char* error = nullptr;
  bool Take(void* out, std::size_t n) {
    if (error != nullptr) return false;
    if (static_cast<std::size_t>(end - p) < n) {
      error = "config image: the payload ends inside a field (truncated, or written for other structs)";
      return false;
    }
    std::memcpy(out, p, n);
    p += n;
    return true;
  }
  /// A count of elements that each take at least one byte: never more than the bytes left.
  bool Count(std::uint32_t& n) {
    std::uint8_t b[4];
    if (!Take(b, 4)) return false;
    n = GetU32(b);
    if (n > static_cast<std::size_t>(end - p)) {
      error = "config image: a string or list is longer than the bytes left";
      return false;
    }
    return true;
  }
};

template <class T>
void DecodeValue(T& value, Reader& in) {
  if (in.error != nullptr) return;
  if constexpr (std::is_same_v<T, bool>) {
    std::uint8_t b = 0;
    if (!in.Take(&b, 1)) return;
    if (b > 1) {
      in.error = "config image: a bool is neither 0 nor 1";
      return;
    }
    value = b == 1;
  } else if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    in.Take(&value, sizeof(T));
  } else if constexpr (std::is_array_v<T> || IsStdArray<T>::value) {
    for (auto& element : value) DecodeValue(element, in);
  } else if constexpr (std::is_same_v<T, std::string>) {
    std::uint32_t n = 0;
    if (!in.Count(n)) return;
    value.assign(reinterpret_cast<const char*>(in.p), n);
    in.p += n;
  } else if constexpr (IsStdVector<T>::value) {
    std::uint32_t n = 0;
    if (!in.Count(n)) return;
    value.assign(n, typename T::value_type{});
    for (auto& element : value) DecodeValue(element, in);
  } else if constexpr (IsEigenMatrix<T>::value) {
    for (Eigen::Index i = 0; i < value.size(); ++i) DecodeValue(value.data()[i], in);
  } else {
    ForEachField(value, [&](auto& member) { DecodeValue(member, in); });
  }
}

}  // namespace detail

/// CRC-32 (IEEE, reflected, init and final xor 0xFFFFFFFF).
inline std::uint32_t Crc32(const std::uint8_t* data, std::size_t n) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

/// The schema hash of T as this build's compiler lays out its members.
template <class T>
std::uint64_t SchemaOf() {
  detail::Fnv64 fnv;
  const T sample{};
  detail::HashShape(sample, fnv);
  return fnv.h;
}

/// The image of `value` (header + payload).
template <class T>
std::vector<std::uint8_t> Encode(const T& value) {
  std::vector<std::uint8_t> payload;
  detail::EncodeValue(value, payload);
  std::vector<std::uint8_t> image;
  image.reserve(kHeaderBytes + payload.size());
  const char magic[4] = {'W', 'B', 'C', 'I'};
  detail::PutBytes(image, magic, 4);
  detail::PutU32(image, kFormatVersion);
  const std::uint64_t schema = SchemaOf<T>();
  detail::PutU32(image, static_cast<std::uint32_t>(schema));
  detail::PutU32(image, static_cast<std::uint32_t>(schema >> 32));
  detail::PutU32(image, static_cast<std::uint32_t>(payload.size()));
  detail::PutU32(image, Crc32(payload.data(), payload.size()));
  image.insert(image.end(), payload.begin(), payload.end());
  return image;
}

/// Fills `value` from `image`; false with a reason in `error` (a static
/// string) and `value` unspecified. The reason names what to do.
template <class T>
bool Decode(const std::uint8_t* image, std::size_t size, T& value, const char*& error) {
  if (image == nullptr || size < kHeaderBytes) {
    error = "config image: shorter than its 24-byte header";
    return false;
  }
  if (std::memcmp(image, "WBCI", 4) != 0) {
    error = "config image: bad magic (not a configuration image)";
    return false;
  }
  if (detail::GetU32(image + 4) != kFormatVersion) {
    error = "config image: another format version than this build reads";
    return false;
  }
  const std::uint64_t schema =
      static_cast<std::uint64_t>(detail::GetU32(image + 8)) | static_cast<std::uint64_t>(detail::GetU32(image + 12)) << 32;
  if (schema != SchemaOf<T>()) {
    error = "config image: written for other config structs than this build's (a member was added, removed or "
            "retyped): regenerate it (docs/configuration.md)";
    return false;
  }
  const std::uint32_t payload_size = detail::GetU32(image + 16);
  if (payload_size != size - kHeaderBytes) {
    error = "config image: the header's payload size differs from the image's";
    return false;
  }
  if (detail::GetU32(image + 20) != Crc32(image + kHeaderBytes, payload_size)) {
    error = "config image: CRC mismatch (corrupted)";
    return false;
  }
  detail::Reader in{image + kHeaderBytes, image + size};
  detail::DecodeValue(value, in);
  if (in.error != nullptr) {
    error = in.error;
    return false;
  }
  if (in.p != in.end) {
    error = "config image: bytes left over after the last field";
    return false;
  }
  error = nullptr;
  return true;
}

}  // namespace wbc::central::config_image
