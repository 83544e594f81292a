// FuzzInput: reads the settings of a fuzzed call off the front of the input, then the rest is
// the file. Running out of bytes gives zeros, so every input is valid.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>

namespace strata::fuzz {

class FuzzInput {
  public:
    explicit FuzzInput(std::string_view data) : data_(data) {}

    uint8_t Byte() {
        if (data_.empty()) return 0;
        const auto b = static_cast<uint8_t>(data_.front());
        data_.remove_prefix(1);
        return b;
    }
    int16_t Int16() { return static_cast<int16_t>(Byte() | Byte() << 8); }
    /// Any double, NaN and infinities included: the library must check what it is given.
    double Double() {
        uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits |= uint64_t(Byte()) << (8 * i);
        double value;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }
    /// What is left: the file.
    std::string_view Rest() const { return data_; }

  private:
    std::string_view data_;
};

}  // namespace strata::fuzz
