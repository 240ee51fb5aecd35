// A thread-safe map from names to factories: the one mechanism behind the percept-source,
// kicker-policy and keeper-policy registries.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace spotkick::sim {

template <typename Factory>
class NamedRegistry {
 public:
  explicit NamedRegistry(std::map<std::string, Factory> shipped) : factories_(std::move(shipped)) {}

  /// Registers FACTORY under NAME, replacing one of that name.
  void add(const std::string& name, Factory factory) {
    std::lock_guard<std::mutex> lock(mutex_);
    factories_[name] = std::move(factory);
  }
  /// The factory of NAME, or an empty one.
  Factory find(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = factories_.find(name);
    return it == factories_.end() ? Factory{} : it->second;
  }
  /// Registered names, sorted.
  std::vector<std::string> names() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const auto& entry : factories_) out.push_back(entry.first);
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, Factory> factories_;
};

}  // namespace spotkick::sim
