#pragma once
// A volume's samples in the type they were stored in: uint8 ... float64 as read from a file (so a
// uint8 volume takes one byte per sample), converted to double only where a value is used. Code
// that builds volumes from doubles keeps doing so: a std::vector<double> converts to float64
// Samples, and float64 Samples can be grown and written like that vector (the "float64 only"
// members below, which throw std::logic_error on any other type).
// Hot loops read through visit() (one dispatch on the type, then a typed span), not operator[]
// (one dispatch per sample).
#include <compare>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace tptd {

// The stored sample types; their order is the order of Samples' alternatives.
enum class SampleType : std::uint8_t {
  uint8,
  int16,
  uint16,
  float32,
  float64,
  int8,
  int32,
  uint32
};

// Bytes per sample: 1, 2, 4 or 8.
constexpr std::size_t sample_bytes(SampleType type) {
  switch (type) {
    case SampleType::uint8:
    case SampleType::int8:
      return 1;
    case SampleType::int16:
    case SampleType::uint16:
      return 2;
    case SampleType::float32:
    case SampleType::int32:
    case SampleType::uint32:
      return 4;
    case SampleType::float64:
      return 8;
  }
  return 8;
}

class Samples {
 public:
  using Storage =
      std::variant<std::vector<std::uint8_t>, std::vector<std::int16_t>, std::vector<std::uint16_t>,
                   std::vector<float>, std::vector<double>, std::vector<std::int8_t>,
                   std::vector<std::int32_t>, std::vector<std::uint32_t>>;

  // Whether T is one of the stored types.
  template <class T>
  static constexpr bool is_sample_type =
      std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::int16_t> ||
      std::is_same_v<T, std::uint16_t> || std::is_same_v<T, float> || std::is_same_v<T, double> ||
      std::is_same_v<T, std::int8_t> || std::is_same_v<T, std::int32_t> ||
      std::is_same_v<T, std::uint32_t>;

  // No samples, float64.
  Samples() : store_(std::in_place_index<4>) {}
  // float64 samples (implicit: a Volume's values can be assigned a std::vector<double>).
  Samples(std::vector<double> values) : store_(std::in_place_index<4>, std::move(values)) {}
  Samples(std::initializer_list<double> values) : Samples(std::vector<double>(values)) {}
  // Samples of the stored type T, kept as they are.
  template <class T>
  requires(is_sample_type<T> && !std::is_same_v<T, double>) explicit Samples(std::vector<T> values)
      : store_(std::move(values)) {}
  // n zero samples of `type`.
  Samples(SampleType type, std::size_t n) : store_(make_storage(type)) {
    std::visit([n](auto& v) { v.resize(n); }, store_);
  }

  SampleType type() const { return SampleType(store_.index()); }
  std::size_t size() const {
    return std::visit([](const auto& v) { return v.size(); }, store_);
  }
  bool empty() const { return size() == 0; }
  // The samples' bytes as stored: size() * sample_bytes(type()).
  std::size_t bytes() const { return size() * sample_bytes(type()); }

  // Sample i, exactly, as a double (one dispatch on the type per call: not for hot loops).
  double operator[](std::size_t i) const {
    switch (type()) {
      case SampleType::uint8:
        return double(std::get<0>(store_)[i]);
      case SampleType::int16:
        return double(std::get<1>(store_)[i]);
      case SampleType::uint16:
        return double(std::get<2>(store_)[i]);
      case SampleType::float32:
        return double(std::get<3>(store_)[i]);
      case SampleType::float64:
        return std::get<4>(store_)[i];
      case SampleType::int8:
        return double(std::get<5>(store_)[i]);
      case SampleType::int32:
        return double(std::get<6>(store_)[i]);
      case SampleType::uint32:
        return double(std::get<7>(store_)[i]);
    }
    return 0;
  }

  // f(std::span<const T>) for the stored type T; returns what f returns.
  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit(
        [&f](const auto& v) -> decltype(auto) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          return f(std::span<const T>(v.data(), v.size()));
        },
        store_);
  }

  // The samples when they are stored as T, else nullptr.
  template <class T>
  const T* data() const {
    const auto* v = std::get_if<std::vector<T>>(&store_);
    return v ? v->data() : nullptr;
  }
  // The stored type's writable samples; std::logic_error unless stored as T.
  template <class T>
  std::vector<T>& typed() {
    auto* v = std::get_if<std::vector<T>>(&store_);
    if (!v) throw std::logic_error("Samples: not stored as the type asked for");
    return *v;
  }

  // A copy as doubles (exact), or the float64 vector itself when moved from.
  std::vector<double> to_doubles() const& {
    return visit([](auto s) { return std::vector<double>(s.begin(), s.end()); });
  }
  std::vector<double> to_doubles() && {
    if (auto* v = std::get_if<4>(&store_)) return std::move(*v);
    return std::as_const(*this).to_doubles();
  }
  operator std::vector<double>() const { return to_doubles(); }

  // Reading iteration (every type): yields doubles.
  class ConstIterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = double;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = double;
    ConstIterator() = default;
    ConstIterator(const Samples* s, std::size_t i) : s_(s), i_(i) {}
    double operator*() const { return (*s_)[i_]; }
    double operator[](difference_type d) const { return (*s_)[i_ + std::size_t(d)]; }
    ConstIterator& operator++() { return ++i_, *this; }
    ConstIterator operator++(int) { return {s_, i_++}; }
    ConstIterator& operator--() { return --i_, *this; }
    ConstIterator operator--(int) { return {s_, i_--}; }
    ConstIterator& operator+=(difference_type d) { return i_ += std::size_t(d), *this; }
    ConstIterator& operator-=(difference_type d) { return i_ -= std::size_t(d), *this; }
    friend ConstIterator operator+(ConstIterator a, difference_type d) { return a += d; }
    friend ConstIterator operator+(difference_type d, ConstIterator a) { return a += d; }
    friend ConstIterator operator-(ConstIterator a, difference_type d) { return a -= d; }
    friend difference_type operator-(const ConstIterator& a, const ConstIterator& b) {
      return difference_type(a.i_) - difference_type(b.i_);
    }
    friend bool operator==(const ConstIterator& a, const ConstIterator& b) { return a.i_ == b.i_; }
    friend auto operator<=>(const ConstIterator& a, const ConstIterator& b) {
      return a.i_ <=> b.i_;
    }

   private:
    const Samples* s_ = nullptr;
    std::size_t i_ = 0;
  };
  using value_type = double;
  using const_iterator = ConstIterator;
  using iterator = double*;
  ConstIterator begin() const { return {this, 0}; }
  ConstIterator end() const { return {this, size()}; }

  // float64 only (std::logic_error otherwise): the samples as the std::vector<double> they are,
  // and that vector's members for the code that builds volumes sample by sample.
  std::vector<double>& doubles() { return typed<double>(); }
  double* begin() { return doubles().data(); }
  double* end() { return doubles().data() + doubles().size(); }
  void push_back(double x) { doubles().push_back(x); }
  void pop_back() { doubles().pop_back(); }
  void reserve(std::size_t n) { doubles().reserve(n); }
  void resize(std::size_t n, double x = 0) { doubles().resize(n, x); }
  template <class It>
  void assign(It first, It last) {
    doubles().assign(first, last);
  }
  void assign(std::size_t n, double x) { doubles().assign(n, x); }

  // Same type and the same samples.
  friend bool operator==(const Samples& a, const Samples& b) { return a.store_ == b.store_; }

 private:
  static Storage make_storage(SampleType type) {
    switch (type) {
      case SampleType::uint8:
        return Storage(std::in_place_index<0>);
      case SampleType::int16:
        return Storage(std::in_place_index<1>);
      case SampleType::uint16:
        return Storage(std::in_place_index<2>);
      case SampleType::float32:
        return Storage(std::in_place_index<3>);
      case SampleType::float64:
        return Storage(std::in_place_index<4>);
      case SampleType::int8:
        return Storage(std::in_place_index<5>);
      case SampleType::int32:
        return Storage(std::in_place_index<6>);
      case SampleType::uint32:
        return Storage(std::in_place_index<7>);
    }
    return Storage(std::in_place_index<4>);
  }

  Storage store_;
};

}  // namespace tptd
