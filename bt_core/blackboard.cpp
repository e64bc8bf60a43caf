#include "bt_core/blackboard.hpp"

#include <algorithm>

namespace dronebee::bt {

// ---- Entry ----------------------------------------------------------------------------------

void Entry::touched(ScriptValue script_number) {
  has_value_ = true;
  script_number_ = std::move(script_number);
  ++sequence_;
  const auto& ctx = owner_->context_;
  if (ctx) {
    stamp_ = ctx->now;
    if (!ctx->on_write.empty())
      for (const auto& cb : ctx->on_write) cb(*this);
  }
}

void Entry::throwTypeChange(const std::string& given) const {
  throw RuntimeError("blackboard entry '" + key_ + "' has type " + type_->name + "; a value of type " + given +
                     " cannot be stored in it");
}

void Entry::setFromText(std::string_view text) {
  type_->parse(text, *holder_, owner_->context_ ? owner_->context_->enums : nullptr);
  touched();
}

void Entry::setFromScript(const ScriptValue& v) {
  if (!type_->scriptable) throwTypeChange(v.typeName());
  if (v.isNumber() && type_ == &typeInfoOf<std::string>()) {
    // `n := 3` before <Switch3 variable="{n}" case_1="3">: BT.CPP runs it, reading "3"
    slot<std::string>() = btcppNumberText(v);
    touched(v);
    return;
  }
  if (type_ == &anyTypeInfo() && has_value_) {
    // An untyped entry keeps the kind of value it was first given: the script's "type change".
    const ScriptValue& old = static_cast<TypedHolder<ScriptValue>*>(holder_.get())->value;
    const bool same = (old.isNumber() && v.isNumber()) || (old.isBool() && v.isBool()) ||
                      (old.isString() && v.isString()) || old.empty();
    if (!same)
      throw RuntimeError("script: variable '" + key_ + "' holds a " + old.typeName() + "; assigning a " + v.typeName() +
                         " would change its type");
  }
  type_->fromScript(v, *holder_, owner_->context_ ? owner_->context_->enums : nullptr);
  touched();
}

void Entry::copyFrom(const Entry& other) {
  if (!other.has_value_) throw RuntimeError("blackboard entry '" + other.key_ + "' has no value yet");
  if (other.type_ == type_) {
    type_->copy(*other.holder_, *holder_);
    touched(other.script_number_);
  } else if (type_ == &typeInfoOf<std::string>()) {
    slot<std::string>() = other.toText();
    touched();
  } else if (other.type_ == &typeInfoOf<std::string>()) {
    setFromText(static_cast<const TypedHolder<std::string>*>(other.holder_.get())->value);
  } else {
    setFromScript(other.toScript());
  }
}

ScriptValue Entry::toScript() const {
  ScriptValue out;
  if (!has_value_) return out;
  if (!script_number_.empty()) return script_number_;
  if (!type_->toScript(*holder_, out))
    throw RuntimeError("blackboard entry '" + key_ + "' of type " + type_->name + " cannot be used in a script");
  return out;
}

void Entry::retype(const TypeInfo& type) {
  if (type_ == &type) return;
  const bool had = has_value_;
  ScriptValue old;
  if (had) old = toScript();
  type_ = &type;
  holder_ = type.make();
  has_value_ = false;
  if (had) setFromScript(old);
}

// ---- Blackboard -----------------------------------------------------------------------------

Blackboard::Ptr Blackboard::create(Ptr parent) {
  Ptr bb(new Blackboard(std::move(parent)));
  if (!bb->context_) bb->context_ = std::make_shared<BlackboardContext>();
  return bb;
}

Blackboard& Blackboard::root() {
  Blackboard* b = this;
  while (b->parent_) b = b->parent_.get();
  return *b;
}

Entry* Blackboard::getEntry(std::string_view key) {
  if (!key.empty() && key.front() == '@') return root().getEntry(key.substr(1));
  const std::string k(key);
  if (auto it = entries_.find(k); it != entries_.end()) return it->second.get();
  if (parent_) {
    if (auto r = remaps_.find(k); r != remaps_.end()) return parent_->getEntry(r->second);
    if (autoremap_) return parent_->getEntry(key);
  }
  return nullptr;
}

Entry& Blackboard::declare(std::string_view key, const TypeInfo& type, bool materialize) {
  if (!key.empty() && key.front() == '@') return root().declare(key.substr(1), type, materialize);
  const std::string k(key);
  if (parent_) {
    if (auto r = remaps_.find(k); r != remaps_.end()) return parent_->declare(r->second, type, materialize);
  }
  Entry* existing = nullptr;
  if (auto it = entries_.find(k); it != entries_.end())
    existing = it->second.get();
  else if (parent_ && autoremap_)
    return parent_->declare(key, type, materialize);
  if (!existing) {
    auto entry = std::make_unique<Entry>(k, type, this);
    existing = entry.get();
    entries_.emplace(k, std::move(entry));
  } else if (&existing->type() != &type && &type != &anyTypeInfo()) {
    if (&existing->type() != &anyTypeInfo())
      throw RuntimeError("blackboard key '" + k + "' is used with type " + existing->type().name + " and with type " +
                         type.name);
    existing->retype(type);
  }
  if (materialize) existing->markExisting();
  return *existing;
}

Entry& Blackboard::declareLocal(const std::string& key) {
  auto& slot = entries_[key];
  if (!slot) slot = std::make_unique<Entry>(key, anyTypeInfo(), this);
  slot->markExisting();
  return *slot;
}

bool Blackboard::unset(const std::string& key) {
  auto it = entries_.find(key);
  if (it == entries_.end()) return false;
  it->second->unset();
  return true;
}

void Blackboard::addRemap(const std::string& child_key, const std::string& parent_key) {
  remaps_[child_key] = parent_key;
}

std::vector<std::string> Blackboard::localKeys() const {
  std::vector<std::string> keys;
  keys.reserve(entries_.size());
  for (const auto& [k, e] : entries_) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace dronebee::bt
