#include "worker/SettingsMailbox.h"

namespace sa::ui {

quint64 SettingsMailbox::post(int run, const Scenario& s) {
    std::lock_guard lock(mutex_);
    contents_.settings[run] = s;
    const quint64 gen = ++contents_.generation;
    full_.store(true, std::memory_order_release);
    return gen;
}

void SettingsMailbox::queue(SetChange c) {
    std::lock_guard lock(mutex_);
    contents_.changes.push_back(std::move(c));
    full_.store(true, std::memory_order_release);
}

SettingsMailbox::Contents SettingsMailbox::take() {
    std::lock_guard lock(mutex_);
    Contents out;
    out.settings.swap(contents_.settings);
    out.changes.swap(contents_.changes);
    out.generation = contents_.generation;  // the count goes on
    full_.store(false, std::memory_order_relaxed);
    return out;
}

}  // namespace sa::ui
