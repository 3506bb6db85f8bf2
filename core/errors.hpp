#pragma once
// Typed errors. Every error that reaches the user is one of these; the program prints
// what() on one line and exits non-zero.

#include <stdexcept>
#include <string>

namespace trestle {

// Where something was written in an input file. line and column count from 1;
// an empty file means "not from a file" (a model built in code).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  bool known() const { return !file.empty(); }
  // "deck.xml:12:5" or "deck.xml" when line is unknown, "" when not from a file.
  std::string str() const;
};

// Bad input: a malformed deck, an unknown name, an out-of-range number, a missing reference.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// A model that is well-formed but cannot be analysed (a mechanism, a DOF with no stiffness).
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A numerical failure inside a solver (factorization, eigen-solver convergence).
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A result file that could not be written (a full disk, a folder without write permission);
// the message names the file and the system's reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace trestle
