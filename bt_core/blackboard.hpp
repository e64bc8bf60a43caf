#pragma once
// Key/value store of a tree. One Blackboard per subtree instance; a child blackboard sees its
// parent's entries only through explicit remaps (port="{parent_key}") or _autoremap, and any
// blackboard reaches the root's entries with "@key". Entries are typed once, when the tree is
// built, so ports read and write them without lookups or conversions while ticking.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "bt_core/clock.hpp"
#include "bt_core/type_info.hpp"

namespace dronebee::bt {

class Blackboard;

/// Shared by every blackboard of one tree: the tick's time stamp and write observers.
struct BlackboardContext {
  Nanoseconds now = 0;
  const EnumTable* enums = nullptr;
  std::vector<std::function<void(const class Entry&)>> on_write;
};

class Entry {
 public:
  Entry(std::string key, const TypeInfo& type, Blackboard* owner)
      : key_(std::move(key)), type_(&type), holder_(type.make()), owner_(owner) {}

  const std::string& key() const { return key_; }
  const TypeInfo& type() const { return *type_; }
  bool hasValue() const { return has_value_; }
  /// True once a port declared the key or a value was written. Scripts pre-resolve the variables
  /// they mention without making them exist, so `x = 1` on an unknown x still fails.
  bool exists() const { return exists_ || has_value_; }
  void markExisting() { exists_ = true; }
  std::uint64_t sequence() const { return sequence_; }
  Nanoseconds stamp() const { return stamp_; }
  const Blackboard& owner() const { return *owner_; }
  const ValueHolder& holder() const { return *holder_; }

  /// Pointer to the value when the entry holds exactly T, else null (no conversion).
  template <class T>
  const T* exact() const {
    return (type_ == &typeInfoOf<T>() && has_value_) ? &static_cast<const TypedHolder<T>*>(holder_.get())->value
                                                     : nullptr;
  }
  /// Reads the value as T, converting from text or script values where that is meaningful.
  /// Throws RuntimeError when unset or not convertible.
  template <class T>
  T get() const;

  /// Writes a T. Throws RuntimeError on a type change (an int entry given a std::string, say).
  template <class T>
  void set(T value);
  void setFromText(std::string_view text);
  /// A script's assignment. A number into a std::string entry is stored as BT.CPP's text of it
  /// (std::to_string, so 3.5 reads "3.500000"), and scripts go on reading the number itself, as
  /// BT.CPP keeps the number in the entry.
  void setFromScript(const ScriptValue& v);
  void copyFrom(const Entry& other);
  /// Script view of the value; empty ScriptValue when unset. Throws when not scriptable.
  ScriptValue toScript() const;
  std::string toText() const { return has_value_ ? type_->format(*holder_) : std::string(); }
  void clear() {
    has_value_ = false;
    script_number_ = ScriptValue();
  }
  /// Removes the value and the entry's existence, as BT.CPP's Blackboard::unset erases the entry:
  /// `x = 1` fails again until `x := 1`. The entry object stays (nodes hold it) with its type, and
  /// its sequence keeps counting, so a later write is always seen as an update.
  void unset() {
    clear();
    exists_ = false;
  }

  /// Build-time only: gives an untyped ("any") entry that holds no value yet its final type.
  void retype(const TypeInfo& type);

 private:
  template <class T>
  T& slot() {
    return static_cast<TypedHolder<T>*>(holder_.get())->value;
  }
  /// Marks a write. `script_number` is the number a script stored as text (else empty).
  void touched(ScriptValue script_number = ScriptValue());
  [[noreturn]] void throwTypeChange(const std::string& given) const;

  std::string key_;
  const TypeInfo* type_;
  std::unique_ptr<ValueHolder> holder_;
  Blackboard* owner_;
  bool has_value_ = false;
  bool exists_ = false;
  std::uint64_t sequence_ = 0;
  Nanoseconds stamp_ = 0;
  ScriptValue script_number_;  // see setFromScript(); empty unless a script stored a number as text
};

class Blackboard {
 public:
  using Ptr = std::shared_ptr<Blackboard>;
  static Ptr create(Ptr parent = nullptr);

  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;

  /// Resolves a key through '@', local entries, remaps and autoremap. Null when absent.
  Entry* getEntry(std::string_view key);
  const Entry* getEntry(std::string_view key) const { return const_cast<Blackboard*>(this)->getEntry(key); }
  /// Finds or creates the entry a key resolves to. An "any" entry is retyped to a concrete type;
  /// two concrete types conflict (RuntimeError).
  /// `materialize` = false only for script pre-resolution (see Entry::exists()).
  Entry& declare(std::string_view key, const TypeInfo& type, bool materialize = true);

  /// An entry of this blackboard itself, ignoring remaps and autoremap (untyped if new).
  Entry& declareLocal(const std::string& key);
  /// Removes the value of an entry of this blackboard itself (Entry::unset()), as BT.CPP's
  /// Blackboard::unset() erases only its own storage: a key remapped or autoremapped to a parent,
  /// and "@key", are left alone. False when there is no such entry.
  bool unset(const std::string& key);

  /// Maps `child_key` of this blackboard onto `parent_key` of the parent ("@k" for the root).
  void addRemap(const std::string& child_key, const std::string& parent_key);
  void enableAutoRemap(bool on) { autoremap_ = on; }
  bool autoRemap() const { return autoremap_; }
  const std::map<std::string, std::string>& remaps() const { return remaps_; }

  /// Convenience access by key for application code and leaves (a map lookup each call).
  /// Writes into the existing entry (converting, or refusing a type change), else creates one.
  template <class T>
  void set(std::string_view key, T value) {
    Entry* e = getEntry(key);
    (e ? *e : declare(key, typeInfoOf<T>())).set(std::move(value));
  }
  template <class T>
  std::optional<T> get(std::string_view key) const {
    const Entry* e = getEntry(key);
    if (!e || !e->hasValue()) return std::nullopt;
    return e->get<T>();
  }

  Blackboard* parent() const { return parent_.get(); }
  Blackboard& root();
  /// Local keys, sorted.
  std::vector<std::string> localKeys() const;
  const std::shared_ptr<BlackboardContext>& context() const { return context_; }
  void setContext(std::shared_ptr<BlackboardContext> ctx) { context_ = std::move(ctx); }

 private:
  explicit Blackboard(Ptr parent) : parent_(std::move(parent)) {
    if (parent_) context_ = parent_->context_;
  }
  Ptr parent_;
  std::unordered_map<std::string, std::unique_ptr<Entry>> entries_;
  std::map<std::string, std::string> remaps_;
  bool autoremap_ = false;
  std::shared_ptr<BlackboardContext> context_;
  friend class Entry;
};

// ---- templates ------------------------------------------------------------------------------

template <class T>
T Entry::get() const {
  if (!has_value_) throw RuntimeError("blackboard entry '" + key_ + "' has no value yet");
  if (type_ == &typeInfoOf<T>()) return static_cast<const TypedHolder<T>*>(holder_.get())->value;
  const EnumTable* enums = owner_->context_ ? owner_->context_->enums : nullptr;
  if constexpr (std::is_same_v<T, std::string>) {
    return toText();
  } else {
    if (type_ == &typeInfoOf<std::string>())
      return convertFromString<T>(static_cast<const TypedHolder<std::string>*>(holder_.get())->value, enums);
    if (type_ == &anyTypeInfo()) {
      TypedHolder<T> out;
      typeInfoOf<T>().fromScript(static_cast<const TypedHolder<ScriptValue>*>(holder_.get())->value, out, enums);
      return out.value;
    }
    if constexpr (detail::kScriptable<T>) {
      ScriptValue sv;
      if (type_->toScript(*holder_, sv)) {
        TypedHolder<T> out;
        typeInfoOf<T>().fromScript(sv, out, enums);
        return out.value;
      }
    }
    throw RuntimeError("blackboard entry '" + key_ + "' holds " + type_->name + ", not " + portTypeName<T>());
  }
}

template <class T>
void Entry::set(T value) {
  if (type_ == &typeInfoOf<T>()) {
    slot<T>() = std::move(value);
  } else if constexpr (detail::kScriptable<T>) {
    ScriptValue sv;
    TypedHolder<T> given;
    given.value = std::move(value);
    detail::toScriptImpl<T>(given, sv);
    if (!type_->scriptable) throwTypeChange(portTypeName<T>());
    type_->fromScript(sv, *holder_, owner_->context_ ? owner_->context_->enums : nullptr);
  } else {
    throwTypeChange(portTypeName<T>());
  }
  touched();
}

}  // namespace dronebee::bt
