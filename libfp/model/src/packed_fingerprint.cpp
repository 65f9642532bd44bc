#include "fp/model/packed_fingerprint.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include "fp/common/error.h"

namespace fp {
namespace {

// Appends the bytes of a trivially copyable value (memcpy: the block has no alignment).
template <typename T>
void Put(std::vector<unsigned char>& out, const T& value) {
  const auto* p = reinterpret_cast<const unsigned char*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

void PutString(std::vector<unsigned char>& out, const std::string& s) {
  Put(out, static_cast<std::uint32_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

// Reads the block in order.
class Reader {
 public:
  explicit Reader(const std::vector<unsigned char>& bytes) : bytes_(bytes) {}

  template <typename T>
  T Get() {
    T value;
    Need(sizeof(T));
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }

  std::string GetString() {
    const auto n = Get<std::uint32_t>();
    Need(n);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), n);
    at_ += n;
    return s;
  }

 private:
  void Need(std::size_t n) const {
    // Only a bug in this file could make a block short; say so rather than read past it.
    if (at_ + n > bytes_.size()) throw Error("PackedFingerprint: a truncated block");
  }

  const std::vector<unsigned char>& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

PackedFingerprint::PackedFingerprint() : PackedFingerprint(Fingerprint()) {}

PackedFingerprint::PackedFingerprint(const Fingerprint& f) {
  // The packed form keeps no ring (a map's nodes are of one ring: topo-slam rejects the
  // camera's lower band and band layers); packing one would silently make its rings one string.
  if (HasRings(f)) {
    throw Error("fingerprint '" + f.id +
                "' has features outside ring 0 (the camera's lower band or band layers): a "
                "map's nodes hold one ring");
  }
  const std::size_t n = f.features.size();
  const bool any_appearance = std::any_of(f.features.begin(), f.features.end(),
                                          [](const Feature& x) { return !x.appearance.empty(); });
  std::size_t size = 4 + 4 + f.id.size() + 4 + f.label.size() + 1 +
                     (f.pose ? 3 * sizeof(double) : 0) + n * (1 + 3 * sizeof(double)) + 1;
  if (any_appearance) {
    for (const Feature& x : f.features) size += 1 + x.appearance.size() * sizeof(float);
  }
  bytes_.reserve(size);  // exactly: a map's nodes hold no spare capacity
  Put(bytes_, static_cast<std::uint32_t>(n));
  PutString(bytes_, f.id);
  PutString(bytes_, f.label);
  Put(bytes_, static_cast<std::uint8_t>(f.pose.has_value()));
  if (f.pose) {
    Put(bytes_, f.pose->x);
    Put(bytes_, f.pose->y);
    Put(bytes_, f.pose->phi);
  }
  for (const Feature& x : f.features) Put(bytes_, x.symbol);
  for (const Feature& x : f.features) Put(bytes_, x.u);
  for (const Feature& x : f.features) Put(bytes_, x.bearing);
  for (const Feature& x : f.features) Put(bytes_, x.value);
  Put(bytes_, static_cast<std::uint8_t>(any_appearance));
  if (any_appearance) {
    for (const Feature& x : f.features) {
      Put(bytes_, static_cast<std::uint8_t>(x.appearance.size()));  // <= kMaxAppearance
      for (std::size_t k = 0; k < x.appearance.size(); ++k) Put(bytes_, x.appearance[k]);
    }
  }
}

Fingerprint PackedFingerprint::Unpack() const {
  Fingerprint f;
  if (bytes_.empty()) return f;  // moved from
  Reader r(bytes_);
  const auto n = r.Get<std::uint32_t>();
  f.id = r.GetString();
  f.label = r.GetString();
  if (r.Get<std::uint8_t>() != 0) {
    Pose2D p;
    p.x = r.Get<double>();
    p.y = r.Get<double>();
    p.phi = r.Get<double>();
    f.pose = p;
  }
  f.features.resize(n);
  for (Feature& x : f.features) x.symbol = r.Get<char>();
  for (Feature& x : f.features) x.u = r.Get<double>();
  for (Feature& x : f.features) x.bearing = r.Get<double>();
  for (Feature& x : f.features) x.value = r.Get<double>();
  if (r.Get<std::uint8_t>() != 0) {
    for (Feature& x : f.features) {
      std::vector<float> values(r.Get<std::uint8_t>());
      for (float& v : values) v = r.Get<float>();
      if (!values.empty()) x.appearance = Appearance(std::move(values));
    }
  }
  return f;
}

std::size_t PackedFingerprint::size() const {
  std::uint32_t n = 0;
  if (bytes_.size() >= sizeof(n)) std::memcpy(&n, bytes_.data(), sizeof(n));  // else moved from
  return n;
}

}  // namespace fp
