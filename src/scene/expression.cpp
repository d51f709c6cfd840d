#include "scene/expression.hpp"

#include "scene/did_you_mean.hpp"

#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

namespace rotviz::scene {

struct Expression::Node {
  enum class Kind { number, vector, name, negate, binary, call } kind = Kind::number;
  double number = 0.0;
  std::string name;  // variable or function name
  std::string ops;   // binary: ops[i] joins children[i] and children[i + 1]; one of + - * / ^
  std::size_t at = 0;  // name, call: the byte of the text where the name begins
  std::vector<std::shared_ptr<const Node>> children;
};

namespace {

using Node = Expression::Node;
using NodePtr = std::shared_ptr<const Node>;

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  NodePtr parse() {
    NodePtr n = sum(0);
    skip_space();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw SceneError("expression '" + s_ + "', column " + std::to_string(pos_ + 1) + ": " + what);
  }
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!accept(c)) fail(std::string("expected '") + c + "'");
  }
  // A left-associative chain a op b op c … is one node evaluated in a loop, so a long flat
  // sum costs no stack depth (only nesting does, and that is limited).
  static NodePtr chain(NodePtr first, std::string ops, std::vector<NodePtr> rest) {
    if (ops.empty()) return first;
    auto n = std::make_shared<Node>();
    n->kind = Node::Kind::binary;
    n->ops = std::move(ops);
    n->children.push_back(std::move(first));
    for (NodePtr& r : rest) n->children.push_back(std::move(r));
    return n;
  }

  NodePtr sum(int depth) {
    NodePtr first = product(depth);
    std::string ops;
    std::vector<NodePtr> rest;
    for (;;) {
      if (accept('+')) {
        ops += '+';
      } else if (accept('-')) {
        ops += '-';
      } else {
        return chain(std::move(first), std::move(ops), std::move(rest));
      }
      rest.push_back(product(depth));
    }
  }
  NodePtr product(int depth) {
    NodePtr first = unary(depth);
    std::string ops;
    std::vector<NodePtr> rest;
    for (;;) {
      if (accept('*')) {
        ops += '*';
      } else if (accept('/')) {
        ops += '/';
      } else {
        return chain(std::move(first), std::move(ops), std::move(rest));
      }
      rest.push_back(unary(depth));
    }
  }
  NodePtr unary(int depth) {
    // Nesting deeper than this is refused, so hostile input cannot exhaust the stack.
    if (depth > kMaxExpressionDepth) {
      fail("nested more than " + std::to_string(kMaxExpressionDepth) + " deep");
    }
    if (accept('-')) {
      auto n = std::make_shared<Node>();
      n->kind = Node::Kind::negate;
      n->children = {unary(depth + 1)};
      return n;
    }
    if (accept('+')) return unary(depth + 1);
    NodePtr base = atom(depth);
    if (accept('^')) return chain(std::move(base), "^", {unary(depth + 1)});  // right-associative
    return base;
  }
  NodePtr atom(int depth) {
    skip_space();
    if (pos_ >= s_.size()) fail("expected a number, a name or '('");
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      NodePtr n = sum(depth + 1);
      expect(')');
      return n;
    }
    if (c == '[') {
      ++pos_;
      auto n = std::make_shared<Node>();
      n->kind = Node::Kind::vector;
      for (int i = 0; i < 3; ++i) {
        if (i > 0) expect(',');
        n->children.push_back(sum(depth + 1));
      }
      expect(']');
      return n;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + pos_;
      char* end = nullptr;
      const double value = std::strtod(begin, &end);
      if (end == begin) fail("malformed number");
      pos_ += static_cast<std::size_t>(end - begin);
      auto n = std::make_shared<Node>();
      n->number = value;
      return n;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) ||
                                  s_[pos_] == '_' || s_[pos_] == '.')) {
        ++pos_;
      }
      auto n = std::make_shared<Node>();
      n->name = s_.substr(start, pos_ - start);
      n->at = start;
      if (accept('(')) {
        n->kind = Node::Kind::call;
        if (!accept(')')) {
          do {
            n->children.push_back(sum(depth + 1));
          } while (accept(','));
          expect(')');
        }
      } else {
        n->kind = Node::Kind::name;
      }
      return n;
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& s_;
  std::size_t pos_ = 0;
};

[[noreturn]] void type_error(const std::string& text, const std::string& what) {
  throw SceneError("expression '" + text + "': " + what);
}

// An error of the value as a whole: "WHERE: expression 'TEXT': WHAT", or without the place.
[[noreturn]] void value_error(const std::string& where, const std::string& text,
                              const std::string& what) {
  throw SceneError((where.empty() ? "" : where + ": ") + "expression '" + text + "': " + what);
}

class Evaluator {
 public:
  Evaluator(const std::string& text, const Variables& vars) : text_(text), vars_(vars) {}

  Value eval(const Node& n) const {
    switch (n.kind) {
      case Node::Kind::number:
        return Value::of(n.number);
      case Node::Kind::vector: {
        Eigen::Vector3d v;
        for (int i = 0; i < 3; ++i) v[i] = scalar(*n.children[i], "a vector component");
        return Value::of(v);
      }
      case Node::Kind::name:
        return lookup(n);
      case Node::Kind::negate: {
        Value v = eval(*n.children[0]);
        v.scalar = -v.scalar;
        v.vector = -v.vector;
        return v;
      }
      case Node::Kind::binary: {
        Value acc = eval(*n.children[0]);
        for (std::size_t i = 0; i < n.ops.size(); ++i) acc = apply(n.ops[i], acc, eval(*n.children[i + 1]));
        return acc;
      }
      case Node::Kind::call:
        return call(n);
    }
    return {};
  }

 private:
  Value lookup(const Node& n) const {
    const std::string& name = n.name;
    if (name == "pi") return Value::of(M_PI);
    if (name == "tau") return Value::of(2 * M_PI);
    if (name == "deg") return Value::of(M_PI / 180.0);
    if (auto v = vars_ ? vars_(name) : std::nullopt) return *v;
    throw UnknownName("expression '" + text_ + "', column " + std::to_string(n.at + 1) +
                          ": unknown name '" + name + "'",
                      name);
  }

  double scalar(const Node& n, const char* role) const {
    const Value v = eval(n);
    if (v.is_vector) type_error(text_, std::string(role) + " must be a number, not a vector");
    return v.scalar;
  }

  Value apply(char op, const Value& a, const Value& b) const {
    if (!a.is_vector && !b.is_vector) {
      switch (op) {
        case '+': return Value::of(a.scalar + b.scalar);
        case '-': return Value::of(a.scalar - b.scalar);
        case '*': return Value::of(a.scalar * b.scalar);
        case '/': return Value::of(a.scalar / b.scalar);
        default: return Value::of(std::pow(a.scalar, b.scalar));
      }
    }
    if (a.is_vector && b.is_vector && (op == '+' || op == '-')) {
      return Value::of(op == '+' ? Eigen::Vector3d(a.vector + b.vector)
                                 : Eigen::Vector3d(a.vector - b.vector));
    }
    if (op == '*' && a.is_vector != b.is_vector) {
      return Value::of(Eigen::Vector3d(a.is_vector ? a.vector * b.scalar : b.vector * a.scalar));
    }
    if (op == '/' && a.is_vector && !b.is_vector) return Value::of(Eigen::Vector3d(a.vector / b.scalar));
    type_error(text_, std::string("'") + op + "' does not apply to " +
                          (a.is_vector ? "a vector" : "a number") + " and " +
                          (b.is_vector ? "a vector" : "a number"));
  }

  Value call(const Node& n) const {
    const std::string& f = n.name;
    std::vector<Value> args;
    for (const auto& c : n.children) args.push_back(eval(*c));
    auto want = [&](std::size_t count) {
      if (args.size() != count) {
        type_error(text_, f + "() takes " + std::to_string(count) + " argument" +
                              (count == 1 ? "" : "s") + ", got " + std::to_string(args.size()));
      }
    };
    auto num = [&](std::size_t i) {
      if (args[i].is_vector) type_error(text_, f + "() argument " + std::to_string(i + 1) + " must be a number");
      return args[i].scalar;
    };
    auto vec = [&](std::size_t i) {
      if (!args[i].is_vector) type_error(text_, f + "() argument " + std::to_string(i + 1) + " must be a vector");
      return args[i].vector;
    };
    using Fn = double (*)(double);
    static const std::pair<const char*, Fn> unary[] = {
        {"sin", [](double x) { return std::sin(x); }},   {"cos", [](double x) { return std::cos(x); }},
        {"tan", [](double x) { return std::tan(x); }},   {"asin", [](double x) { return std::asin(x); }},
        {"acos", [](double x) { return std::acos(x); }}, {"atan", [](double x) { return std::atan(x); }},
        {"sqrt", [](double x) { return std::sqrt(x); }}, {"abs", [](double x) { return std::abs(x); }},
        {"floor", [](double x) { return std::floor(x); }},
    };
    for (const auto& [name, fn] : unary) {
      if (f == name) {
        want(1);
        return Value::of(fn(num(0)));
      }
    }
    if (f == "atan2") { want(2); return Value::of(std::atan2(num(0), num(1))); }
    if (f == "min") { want(2); return Value::of(std::min(num(0), num(1))); }
    if (f == "max") { want(2); return Value::of(std::max(num(0), num(1))); }
    if (f == "clamp") { want(3); return Value::of(std::clamp(num(0), num(1), std::max(num(1), num(2)))); }
    if (f == "lerp") {  // lerp(a, b, s) = a + (b − a) s, for numbers or vectors
      want(3);
      const double s = num(2);
      if (args[0].is_vector || args[1].is_vector) {
        return Value::of(Eigen::Vector3d(vec(0) + (vec(1) - vec(0)) * s));
      }
      return Value::of(num(0) + (num(1) - num(0)) * s);
    }
    if (f == "smoothstep") {  // 3s² − 2s³ of s clamped to [0, 1]: ease in and out
      want(1);
      const double s = std::clamp(num(0), 0.0, 1.0);
      return Value::of(s * s * (3 - 2 * s));
    }
    if (f == "norm") { want(1); return Value::of(vec(0).norm()); }
    if (f == "dot") { want(2); return Value::of(vec(0).dot(vec(1))); }
    if (f == "cross") { want(2); return Value::of(Eigen::Vector3d(vec(0).cross(vec(1)))); }
    if (f == "normalize") {
      want(1);
      const Eigen::Vector3d v = vec(0);
      if (!(v.norm() > 0)) type_error(text_, "normalize() of a zero vector");
      return Value::of(Eigen::Vector3d(v.normalized()));
    }
    if (f == "vec") { want(3); return Value::of(Eigen::Vector3d(num(0), num(1), num(2))); }
    if (f == "x") { want(1); return Value::of(vec(0).x()); }
    if (f == "y") { want(1); return Value::of(vec(0).y()); }
    if (f == "z") { want(1); return Value::of(vec(0).z()); }
    static const std::vector<std::string> functions = {
        "sin",   "cos",   "tan",       "asin", "acos",  "atan", "sqrt",       "abs",
        "floor", "atan2", "min",       "max",  "clamp", "lerp", "smoothstep", "norm",
        "dot",   "cross", "normalize", "vec",  "x",     "y",    "z"};
    throw SceneError("expression '" + text_ + "', column " + std::to_string(n.at + 1) +
                     ": unknown function '" + f + "'" + did_you_mean(f, functions));
  }

  const std::string& text_;
  const Variables& vars_;
};

// Recursion depth is bounded by the parser's nesting limit (chains are flat).
std::size_t count_nodes(const Node& n) {
  std::size_t count = 1;
  for (const auto& c : n.children) count += count_nodes(*c);
  return count;
}

void collect_names(const Node& n, std::set<std::string>& out) {
  if (n.kind == Node::Kind::name) out.insert(n.name);
  for (const auto& c : n.children) collect_names(*c, out);
}

}  // namespace

Expression Expression::parse(const std::string& text) {
  Expression e;
  e.text_ = text;
  e.root_ = Parser(text).parse();
  e.size_ = count_nodes(*e.root_);
  return e;
}

Expression Expression::constant(double value) {
  Expression e;
  auto n = std::make_shared<Node>();
  n->number = value;
  e.root_ = n;
  e.text_ = std::to_string(value);
  return e;
}

Expression Expression::constant(const Eigen::Vector3d& value) {
  Expression e;
  auto n = std::make_shared<Node>();
  n->kind = Node::Kind::vector;
  for (int i = 0; i < 3; ++i) {
    auto c = std::make_shared<Node>();
    c->number = value[i];
    n->children.push_back(c);
  }
  e.root_ = n;
  e.size_ = 4;
  e.text_ = "[" + std::to_string(value[0]) + ", " + std::to_string(value[1]) + ", " +
            std::to_string(value[2]) + "]";
  return e;
}

Expression Expression::placed(const std::string& where) const {
  Expression e = *this;
  e.where_ = where;
  return e;
}

Value Expression::evaluate(const Variables& variables) const {
  try {
    const Value v = Evaluator(text_, variables).eval(*root_);
    const bool finite = v.is_vector ? v.vector.allFinite() : std::isfinite(v.scalar);
    if (!finite) type_error(text_, "the result is not a finite number");
    return v;
  } catch (const UnknownName& e) {
    if (where_.empty()) throw;
    throw UnknownName(scene::placed(where_, e).what(), e.name());
  } catch (const SceneError& e) {
    if (where_.empty()) throw;
    throw scene::placed(where_, e);
  }
}

double Expression::scalar(const Variables& variables) const {
  const Value v = evaluate(variables);
  if (v.is_vector) value_error(where_, text_, "expected a number, got a vector");
  return v.scalar;
}

Eigen::Vector3d Expression::vector(const Variables& variables) const {
  const Value v = evaluate(variables);
  if (!v.is_vector) value_error(where_, text_, "expected a vector [x, y, z], got a number");
  return v.vector;
}

int Expression::count(const Variables& variables, const char* what, int lo, int hi) const {
  const double n = std::round(scalar(variables));
  if (!(n >= lo && n <= hi)) {
    throw SceneError((where_.empty() ? "" : where_ + ": ") + what + " must lie in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(n);
}

std::vector<std::string> Expression::names() const {
  std::set<std::string> out;
  collect_names(*root_, out);
  return {out.begin(), out.end()};
}

}  // namespace rotviz::scene
