// Registers RefCounted-derived classes and binds their methods: one line per
// method, for both the ptrcall path (GDScript with static types, other
// extensions) and the Variant call path (dynamic calls), which checks and
// converts each argument itself.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "convert.h"
#include "names.h"

namespace gdx {

// Base of every bound class: the engine Object this instance belongs to.
struct Instance {
	GDExtensionObjectPtr owner = nullptr;
};

// A class with a member `std::string error_message` has it cleared before
// every bound call but its getter (bound with message_getter), so the message
// always describes the last call, never an older one.
template <class C, class = void> struct HasErrorMessage : std::false_type {};
template <class C> struct HasErrorMessage<C, std::void_t<decltype(std::declval<C &>().error_message)>> : std::true_type {};

template <class M> struct MethodTraits;
template <class C, class R, class... A> struct MethodTraits<R (C::*)(A...)> {
	using Class = C;
	using Return = R;
	using Args = std::tuple<std::decay_t<A>...>;
	static constexpr bool is_const = false;
};
template <class C, class R, class... A> struct MethodTraits<R (C::*)(A...) const> {
	using Class = C;
	using Return = R;
	using Args = std::tuple<std::decay_t<A>...>;
	static constexpr bool is_const = true;
};

// M may be a method of a base of C, the registered class the engine hands us.
template <auto M, class C, bool ClearsMessage> struct Thunk {
	using T = MethodTraits<decltype(M)>;
	using R = typename T::Return;
	using Args = typename T::Args;
	static constexpr std::size_t count = std::tuple_size<Args>::value;

	template <std::size_t... I> static Args ptr_args([[maybe_unused]] const GDExtensionConstTypePtr *args, std::index_sequence<I...>) {
		return Args{Arg<std::tuple_element_t<I, Args>>::from_native(
		        *static_cast<const typename Arg<std::tuple_element_t<I, Args>>::Native *>(args[I]))...};
	}

	static void clear_message([[maybe_unused]] C *self) {
		if constexpr (ClearsMessage && HasErrorMessage<C>::value) {
			self->error_message.clear();
		}
	}

	static void ptrcall(void *, GDExtensionClassInstancePtr instance, const GDExtensionConstTypePtr *args, GDExtensionTypePtr r_ret) {
		C *self = static_cast<C *>(instance);
		clear_message(self);
		Args values = ptr_args(args, std::make_index_sequence<count>{});
		if constexpr (std::is_void_v<R>) {
			std::apply([self](auto &&...a) { (self->*M)(a...); }, values);
		} else {
			R result = std::apply([self](auto &&...a) { return (self->*M)(a...); }, values);
			Arg<std::decay_t<R>>::to_native(static_cast<typename Arg<std::decay_t<R>>::Native *>(r_ret), result);
		}
	}

	template <std::size_t I> static bool read_arg(const GDExtensionConstVariantPtr *args, Args *values, GDExtensionCallError *error) {
		using A = std::tuple_element_t<I, Args>;
		if (from_variant<A>(*static_cast<const Variant *>(args[I]), &std::get<I>(*values))) {
			return true;
		}
		error->error = GDEXTENSION_CALL_ERROR_INVALID_ARGUMENT;
		error->argument = static_cast<int32_t>(I);
		error->expected = Arg<A>::type;
		return false;
	}

	template <std::size_t... I>
	static bool read_args([[maybe_unused]] const GDExtensionConstVariantPtr *args, [[maybe_unused]] Args *values,
	        [[maybe_unused]] GDExtensionCallError *error, std::index_sequence<I...>) {
		return (read_arg<I>(args, values, error) && ...);
	}

	static void call(void *, GDExtensionClassInstancePtr instance, const GDExtensionConstVariantPtr *args, GDExtensionInt argc,
	        GDExtensionVariantPtr r_return, GDExtensionCallError *error) {
		error->error = GDEXTENSION_CALL_OK;
		if (instance == nullptr) {
			error->error = GDEXTENSION_CALL_ERROR_INSTANCE_IS_NULL;
			return;
		}
		if (argc != static_cast<GDExtensionInt>(count)) {
			error->error = argc < static_cast<GDExtensionInt>(count) ? GDEXTENSION_CALL_ERROR_TOO_FEW_ARGUMENTS
			                                                         : GDEXTENSION_CALL_ERROR_TOO_MANY_ARGUMENTS;
			error->expected = static_cast<int32_t>(count);
			return;
		}
		Args values{};
		if (!read_args(args, &values, error, std::make_index_sequence<count>{})) {
			return;
		}
		C *self = static_cast<C *>(instance);
		clear_message(self);
		if constexpr (std::is_void_v<R>) {
			std::apply([self](auto &&...a) { (self->*M)(a...); }, values);
		} else {
			R result = std::apply([self](auto &&...a) { return (self->*M)(a...); }, values);
			// The engine hands over a Nil it will destroy; replace it.
			*static_cast<Variant *>(r_return) = to_variant<std::decay_t<R>>(result);
		}
	}
};

GDExtensionPropertyInfo property_info(GDExtensionVariantType type, const char *name);

template <class C> class ClassBinder {
public:
	explicit ClassBinder(const char *class_name) : class_name_(class_name) {}

	template <auto M> void method(const char *name, std::initializer_list<const char *> arg_names = {}) {
		bind<Thunk<M, C, true>>(name, arg_names);
	}

	// The one method that reads the last call's error message without clearing it.
	template <auto M> void message_getter(const char *name) { bind<Thunk<M, C, false>>(name, {}); }

private:
	template <class Th> void bind(const char *name, std::initializer_list<const char *> arg_names) {
		GDExtensionPropertyInfo ret = property_info(GDEXTENSION_VARIANT_TYPE_NIL, "");
		GDExtensionClassMethodArgumentMetadata ret_meta = GDEXTENSION_METHOD_ARGUMENT_METADATA_NONE;
		if constexpr (!std::is_void_v<typename Th::R>) {
			using RA = Arg<std::decay_t<typename Th::R>>;
			ret = property_info(RA::type, "");
			ret_meta = RA::metadata;
		}
		std::vector<GDExtensionPropertyInfo> infos;
		std::vector<GDExtensionClassMethodArgumentMetadata> metas;
		describe_args<typename Th::Args>(arg_names, &infos, &metas, std::make_index_sequence<Th::count>{});
		GDExtensionClassMethodInfo info{};
		info.name = const_cast<void *>(gdx::name(name));
		info.call_func = &Th::call;
		info.ptrcall_func = &Th::ptrcall;
		info.method_flags = GDEXTENSION_METHOD_FLAG_NORMAL | (Th::T::is_const ? GDEXTENSION_METHOD_FLAG_CONST : 0);
		info.has_return_value = std::is_void_v<typename Th::R> ? 0 : 1;
		info.return_value_info = &ret;
		info.return_value_metadata = ret_meta;
		info.argument_count = static_cast<uint32_t>(Th::count);
		info.arguments_info = infos.data();
		info.arguments_metadata = metas.data();
		api.classdb_register_extension_class_method(api.library, gdx::name(class_name_), &info);
	}

	template <class Args, std::size_t... I>
	static void describe_args(std::initializer_list<const char *> names, std::vector<GDExtensionPropertyInfo> *infos,
	        std::vector<GDExtensionClassMethodArgumentMetadata> *metas, std::index_sequence<I...>) {
		const char *const *n = names.begin();
		const std::size_t have = names.size();
		(infos->push_back(property_info(Arg<std::tuple_element_t<I, Args>>::type, I < have ? n[I] : "arg")), ...);
		(metas->push_back(Arg<std::tuple_element_t<I, Args>>::metadata), ...);
	}

	const char *class_name_;
};

namespace detail {

void register_class(
        const char *class_name, const char *parent, GDExtensionClassCreateInstance2 create, GDExtensionClassFreeInstance free_instance);
GDExtensionObjectPtr construct(const char *class_name, const char *parent, Instance *instance);
void remember_class(const char *class_name);

} // namespace detail

// Registers C (derived from Instance, default-constructible, with a static
// bind(ClassBinder<C>&)) under class_name, extending RefCounted.
template <class C> void register_class(const char *class_name) {
	static const char *stored_name = class_name;
	auto create = [](void *, GDExtensionBool) -> GDExtensionObjectPtr {
		C *instance = new C();
		return detail::construct(stored_name, "RefCounted", instance);
	};
	auto free_instance = [](void *, GDExtensionClassInstancePtr instance) { delete static_cast<C *>(instance); };
	detail::register_class(class_name, "RefCounted", create, free_instance);
	ClassBinder<C> binder(class_name);
	C::bind(binder);
}

// Unregisters every class registered here, newest first.
void unregister_classes();

} // namespace gdx
