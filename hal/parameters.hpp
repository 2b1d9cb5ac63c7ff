#pragma once
// Persistent parameters (flash pages on a board, a file on Linux): a flat
// blob of plain data read at start-up and written on request, with a version
// and a checksum so that a blob of another layout or a torn write is refused.
#include <cstddef>
#include <cstdint>

namespace wbc::hal {

enum class ParameterResult : uint8_t { kOk, kMissing, kWrongSize, kCorrupt, kIoError };

class ParameterStore {
 public:
  virtual ~ParameterStore() = default;
  /// Reads exactly `size` bytes into `out`.
  virtual ParameterResult Load(void* out, size_t size) = 0;
  virtual ParameterResult Save(const void* data, size_t size) = 0;

 protected:
  ParameterStore() = default;
  ParameterStore(const ParameterStore&) = default;
  ParameterStore& operator=(const ParameterStore&) = default;
};

/// A RAM-backed store (tests, the simulator's virtual boards): the same
/// checksum framing a flash store would use.
class RamParameterStore final : public ParameterStore {
 public:
  static constexpr size_t kCapacity = 512;
  ParameterResult Load(void* out, size_t size) override;
  ParameterResult Save(const void* data, size_t size) override;
  /// Flips one stored bit (tests of the corruption check).
  void CorruptByte(size_t index) { blob_[index % kCapacity] ^= 0x01u; }

 private:
  uint8_t blob_[kCapacity] = {};
  size_t size_ = 0;
  uint32_t checksum_ = 0;
  bool written_ = false;
};

/// FNV-1a over the bytes: cheap, and enough to catch a torn or stale blob.
uint32_t Fnv1a(const void* data, size_t size);

}  // namespace wbc::hal
