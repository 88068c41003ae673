#include "forest_text.h"

#include <cctype>
#include <stdexcept>
#include <vector>

namespace pnlidar::classify {
namespace {

bool is_key_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_key_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_scalar_char(char c) { return is_key_char(c) || c == '.' || c == '+' || c == '-'; }

// A cursor over the text that knows its line, for the refusal.
class ForestTextReader {
 public:
  explicit ForestTextReader(const std::string& text) : t_(text) {}

  void read() {
    expect_line("%YAML:1.0");
    expect_line("---");
    while (i_ < t_.size()) block_line();
  }

 private:
  [[noreturn]] void refuse(const std::string& what) const {
    throw std::invalid_argument("random trees: line " + std::to_string(line_) + " of the forest text " + what +
                                " (not a forest as OpenCV writes it)");
  }
  char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
  bool ends_token(std::size_t k) const { return k >= t_.size() || t_[k] == ' ' || t_[k] == '\n'; }
  void next_line() {
    ++i_;
    ++line_;
  }
  void skip_spaces() {
    while (peek() == ' ') ++i_;
  }

  void expect_line(const char* text) {
    const std::string want(text);
    if (t_.compare(i_, want.size(), want) != 0) refuse("is not '" + want + "'");
    i_ += want.size();
    if (peek() != '\n') refuse("is not '" + want + "'");
    next_line();
  }

  // A line outside any flow collection: items, a key and its value, or nothing.
  void block_line() {
    skip_spaces();
    while (peek() == '-' && ends_token(i_ + 1)) {  // an item; "-1." is a number
      ++i_;
      skip_spaces();
    }
    if (is_key_start(peek())) {
      key();
      if (peek() != ':') refuse("has a key without ':'");
      ++i_;
      if (peek() != ' ' && peek() != '\n' && peek() != '\0') refuse("has no space after a key's ':'");
      skip_spaces();
    }
    if (peek() == '[' || peek() == '{') flow(peek() == '[' ? ']' : '}');
    else if (is_scalar_char(peek())) scalar();
    skip_spaces();
    if (peek() == '\0') return;
    if (peek() != '\n') refuse(std::string("has an unexpected '") + peek() + "'");
    next_line();
  }

  void key() {
    while (is_key_char(peek())) ++i_;
  }
  void scalar() {
    if (!is_scalar_char(peek())) refuse("has an empty value");
    while (is_scalar_char(peek())) ++i_;
  }

  // A flow list or map from its opening bracket to `close`, across lines; nested ones too.
  void flow(char close) {
    ++i_;
    for (bool first = true;; first = false) {
      skip_blank();
      if (peek() == close) {
        ++i_;
        return;
      }
      if (!first) {
        if (peek() != ',') refuse("has flow items without ','");
        ++i_;
        skip_blank();
      }
      flow_item(close == '}');
    }
  }
  void flow_item(bool in_map) {
    if (in_map) {
      if (!is_key_start(peek())) refuse("has a flow map entry without a key");
      key();
      if (peek() != ':') refuse("has a flow map entry without ':'");
      ++i_;
      skip_spaces();
    }
    if (peek() == '[' || peek() == '{') flow(peek() == '[' ? ']' : '}');
    else scalar();
  }
  void skip_blank() {
    for (;;) {
      skip_spaces();
      if (peek() != '\n') return;
      next_line();
    }
  }

  const std::string& t_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
};

}  // namespace

void check_forest_text(const std::string& text) { ForestTextReader(text).read(); }

}  // namespace pnlidar::classify
