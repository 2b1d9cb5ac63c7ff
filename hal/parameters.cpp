#include "hal/parameters.hpp"

#include <cstring>

namespace wbc::hal {

uint32_t Fnv1a(const void* data, size_t size) {
  const auto* bytes = static_cast<const uint8_t*>(data);
  uint32_t hash = 2166136261u;
  for (size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 16777619u;
  }
  return hash;
}

ParameterResult RamParameterStore::Load(void* out, size_t size) {
  if (!written_) return ParameterResult::kMissing;
  if (size != size_) return ParameterResult::kWrongSize;
  if (Fnv1a(blob_, size_) != checksum_) return ParameterResult::kCorrupt;
  std::memcpy(out, blob_, size);
  return ParameterResult::kOk;
}

ParameterResult RamParameterStore::Save(const void* data, size_t size) {
  if (size > kCapacity) return ParameterResult::kWrongSize;
  std::memcpy(blob_, data, size);
  size_ = size;
  checksum_ = Fnv1a(blob_, size_);
  written_ = true;
  return ParameterResult::kOk;
}

}  // namespace wbc::hal
