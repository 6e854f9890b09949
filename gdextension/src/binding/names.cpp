#include "names.h"

#include <map>
#include <memory>
#include <string>

namespace gdx {

namespace {

std::map<std::string, std::unique_ptr<StringName>> &cache() {
	static std::map<std::string, std::unique_ptr<StringName>> names;
	return names;
}

std::unique_ptr<String> &empty() {
	static std::unique_ptr<String> text;
	return text;
}

} // namespace

const void *name(const char *text) {
	auto &names = cache();
	auto it = names.find(text);
	if (it == names.end()) {
		it = names.emplace(text, std::make_unique<StringName>(text)).first;
	}
	return it->second->ptr();
}

const void *empty_string() {
	if (!empty()) {
		empty() = std::make_unique<String>(std::string());
	}
	return empty()->ptr();
}

void free_names() {
	cache().clear();
	empty().reset();
}

} // namespace gdx
