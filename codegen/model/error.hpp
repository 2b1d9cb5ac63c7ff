#pragma once
// Errors of the model front end (URDF, robot configuration). Host only: the
// generator throws, prints the message and exits non-zero; nothing here runs
// in firmware. Every message names the file, the line and the element, so a
// user can go straight to the offending input.

#include <stdexcept>
#include <string>

namespace wbc::codegen {

class ModelError : public std::runtime_error {
 public:
  ModelError(const std::string& file, int line, const std::string& element,
             const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + element + ": " + message),
        file_(file), line_(line), element_(element) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& element() const { return element_; }

 private:
  std::string file_;
  int line_;
  std::string element_;
};

}  // namespace wbc::codegen
