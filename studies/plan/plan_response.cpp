#include "studies/plan/plan_response.hpp"

#include <array>
#include <nlohmann/json.hpp>
#include <string_view>
#include <type_traits>
#include <utility>

#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/response_context.hpp"
#include "core/support/text_suggestion.hpp"

namespace cdpr::studies {

namespace {

template <typename Kind>
struct KindTag {
  using type = Kind;
};

template <typename Visit, std::size_t... I>
void for_each_kind(Visit&& visit, std::index_sequence<I...>) {
  (visit(KindTag<std::variant_alternative_t<I, ResponseSettings>>{}), ...);
}

// Calls visit(KindTag<Kind>{}) for every kind, in the order of ResponseSettings.
template <typename Visit>
void for_each_kind(Visit&& visit) {
  for_each_kind(visit, std::make_index_sequence<std::variant_size_v<ResponseSettings>>());
}

// The parser finds a kind by its name: two kinds of one name would hide the second.
template <std::size_t... I>
constexpr bool kinds_named_once(std::index_sequence<I...>) {
  constexpr std::array<std::string_view, sizeof...(I)> names = {std::variant_alternative_t<I, ResponseSettings>::kKind...};
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (std::size_t b = a + 1; b < names.size(); ++b) {
      if (names[a] == names[b]) return false;
    }
  }
  return true;
}
static_assert(kinds_named_once(std::make_index_sequence<std::variant_size_v<ResponseSettings>>()),
              "ResponseSettings: two kinds have the same kKind");

// The hooks a kind may leave out (response_kind.hpp), detected.
template <template <typename> class Hook, typename Kind, typename = void>
struct Has : std::false_type {};
template <template <typename> class Hook, typename Kind>
struct Has<Hook, Kind, std::void_t<Hook<Kind>>> : std::true_type {};

template <typename Kind>
using ValueNamesHook = decltype(std::declval<const Kind&>().value_names(std::declval<const std::string&>()));
template <typename Kind>
using NeedsHook = decltype(std::declval<const Kind&>().needs());
template <typename Kind>
using ApplyHook = decltype(std::declval<Kind&>().apply(std::declval<const ResponseOverrides&>()));

template <typename Kind>
using UnitHook = decltype(Kind::kUnit);

template <typename Kind>
std::vector<std::string> allowed_keys() {
  std::vector<std::string> keys = {"name", "kind"};
  keys.insert(keys.end(), Kind::kKeys.begin(), Kind::kKeys.end());
  return keys;
}

}  // namespace

std::string PlanResponse::kind() const {
  return std::visit([](const auto& alternative) -> std::string { return std::decay_t<decltype(alternative)>::kKind; },
                    settings);
}

std::vector<std::string> PlanResponse::value_names() const {
  return std::visit([&](const auto& alternative) -> std::vector<std::string> {
    if constexpr (Has<ValueNamesHook, std::decay_t<decltype(alternative)>>::value) return alternative.value_names(name);
    return {name};
  }, settings);
}

std::string PlanResponse::unit() const {
  return std::visit([](const auto& alternative) -> std::string {
    using Kind = std::decay_t<decltype(alternative)>;
    // A kind without kUnit measures an error: a compile error here if it has no `of` either.
    if constexpr (Has<UnitHook, Kind>::value) return Kind::kUnit;
    else return alternative.of == ErrorMeasure::kOrientation ? "rad" : "m";
  }, settings);
}

ResponseNeeds PlanResponse::needs() const {
  return std::visit([](const auto& alternative) -> ResponseNeeds {
    if constexpr (Has<NeedsHook, std::decay_t<decltype(alternative)>>::value) return alternative.needs();
    return {};
  }, settings);
}

void PlanResponse::validate(const ResponseCheck& check) const {
  std::visit([&](const auto& alternative) { alternative.validate(check); }, settings);
}

void PlanResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  std::visit([&](const auto& alternative) { alternative.measure(run, out); }, settings);
}

nlohmann::json PlanResponse::to_json() const {
  const nlohmann::json own = std::visit([](const auto& alternative) { return alternative.to_json(); }, settings);
  return {{"name", name}, {"kind", kind()}, {"settings", own}};
}

void PlanResponse::apply(const ResponseOverrides& overrides) {
  std::visit([&](auto& alternative) {
    if constexpr (Has<ApplyHook, std::decay_t<decltype(alternative)>>::value) alternative.apply(overrides);
  }, settings);
}

std::vector<std::string> response_kinds() {
  std::vector<std::string> names;
  for_each_kind([&](auto tag) { names.push_back(decltype(tag)::type::kKind); });
  return names;
}

PlanResponse parse_response(const Section& s) {
  PlanResponse r;
  r.name = s.text("name");
  const std::string kind = s.text("kind");
  bool known = false;
  for_each_kind([&](auto tag) {
    using Kind = typename decltype(tag)::type;
    if (known || kind != Kind::kKind) return;
    known = true;
    reject_unknown(s.source(), s.table(), s.name(), allowed_keys<Kind>());
    r.settings = Kind::parse(s);
  });
  if (!known) fail(s.source(), s.require("kind"), s.key("kind"), core::not_one_of(kind, "response kind", response_kinds()));
  return r;
}

}  // namespace cdpr::studies
