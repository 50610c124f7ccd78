// The core's typed errors: thrown at the boundary with a message a maker understands.
#pragma once

#include <stdexcept>
#include <string>

namespace geodome {

enum class ErrorCode {
    InvalidInput, // a value outside its documented range
    TooLarge,     // a request whose output would not fit in memory
};

class Error : public std::runtime_error {
  public:
    Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ErrorCode code() const { return code_; }

  private:
    ErrorCode code_;
};

} // namespace geodome
