#pragma once

// Writing a plugin: one class per stage type, and in one .cpp file of the plugin
//
//   PNLIDAR_PLUGIN(clustering_adaptive, "Adaptive Euclidean clustering") {
//     registrar.add<AdaptiveClusterStage>("clustering.adaptive");
//   }
//
// built with pnlidar_add_plugin(). Registration is an explicit function, not a static
// initialiser, so nothing depends on the linker keeping an unused object or on the order
// in which libraries initialise.

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <boost/dll/alias.hpp>

#include "pnlidar/build_fingerprint.h"
#include "pnlidar/contract.h"
#include "pnlidar/export.h"
#include "pnlidar/stage.h"
#include "pnlidar/version.h"

namespace pnlidar {

namespace detail {

// The outcome of one call into plugin code. Exceptions never leave the plugin: they are
// caught in code compiled into the plugin itself and come back as this.
struct Outcome {
  bool ok = true;
  std::string message;
  std::string param;  // set when the failure is about one parameter (ParamError)
};

template <class F>
Outcome guard(F&& f) noexcept {
  try {
    f();
    return {};
  } catch (const ParamError& e) {
    return {false, e.what(), e.param()};
  } catch (const std::exception& e) {
    return {false, e.what(), {}};
  } catch (...) {
    return {false, "unknown exception (not derived from std::exception)", {}};
  }
}

// The framework's only way into a stage instance.
class PNLIDAR_API StageHandle {
 public:
  virtual ~StageHandle();
  virtual Outcome open(StageContext& ctx, const Params& params) noexcept = 0;
  virtual Outcome process(FrameContext& frame) noexcept = 0;
  virtual Outcome finish(FrameContext& frame) noexcept = 0;
  virtual Outcome close(StageContext& ctx) noexcept = 0;
  virtual Outcome reset() noexcept = 0;
  virtual Outcome metrics(nlohmann::json& out) const noexcept = 0;
};

template <class T>
class GuardedStage final : public StageHandle {
 public:
  Outcome open(StageContext& ctx, const Params& params) noexcept override {
    return guard([&] { stage_.open(ctx, params); });
  }
  Outcome process(FrameContext& frame) noexcept override {
    return guard([&] { stage_.process(frame); });
  }
  Outcome finish(FrameContext& frame) noexcept override {
    // Through the base: a stage with a helper of its own called finish() hides the virtual by
    // name, and must still compile (and get Stage's default) without renaming it.
    return guard([&] { static_cast<Stage&>(stage_).finish(frame); });
  }
  Outcome close(StageContext& ctx) noexcept override {
    return guard([&] { stage_.close(ctx); });
  }
  Outcome reset() noexcept override {
    return guard([&] { stage_.reset(); });
  }
  Outcome metrics(nlohmann::json& out) const noexcept override {
    return guard([&] { out = stage_.metrics(); });
  }

 private:
  T stage_;
};

using StageFactory = std::unique_ptr<StageHandle> (*)(Outcome& outcome) noexcept;
using ValidateFn = Outcome (*)(const Params& params, std::vector<ParamIssue>& issues) noexcept;

}  // namespace detail

// A registered stage type.
struct StageTypeInfo {
  std::string type;      // "<family>.<name>"
  Contract contract;
  detail::StageFactory factory = nullptr;
  detail::ValidateFn validate = nullptr;
  std::string library;   // the plugin file it came from ("" for in-process registration)
  std::string plugin;    // the plugin's name
};

// Handed to a plugin's registration function.
class PNLIDAR_API Registrar {
 public:
  virtual ~Registrar();

  template <class T>
  void add(std::string type) {
    static_assert(std::is_base_of_v<Stage, T>, "a stage type must derive from pnlidar::Stage");
    static_assert(std::is_default_constructible_v<T>, "a stage type must be default constructible");
    static_assert(requires(Contract& c) { T::declare(c); },
                  "a stage type must define static void declare(pnlidar::Contract&)");
    StageTypeInfo info;
    info.type = std::move(type);
    detail::Outcome declared = detail::guard([&] { T::declare(info.contract); });
    if (!declared.ok) {
      error("stage type '" + info.type + "': declare() failed: " + declared.message);
      return;
    }
    info.factory = [](detail::Outcome& outcome) noexcept -> std::unique_ptr<detail::StageHandle> {
      std::unique_ptr<detail::StageHandle> made;
      outcome = detail::guard([&] { made = std::make_unique<detail::GuardedStage<T>>(); });
      return made;
    };
    if constexpr (requires(const Params& p, std::vector<ParamIssue>& v) { T::validate(p, v); }) {
      info.validate = [](const Params& p, std::vector<ParamIssue>& issues) noexcept {
        return detail::guard([&] { T::validate(p, issues); });
      };
    }
    add_type(std::move(info));
  }

  // Records a registration problem; the loader reports it with the library's name.
  virtual void error(std::string message) = 0;

 protected:
  virtual void add_type(StageTypeInfo info) = 0;
};

// What every plugin exports (as the alias "pnlidar_plugin_manifest_v1"): plain data, read
// before any of the plugin's code runs.
struct PluginManifest {
  std::uint32_t abi_version;
  const char* framework_version;
  const char* build_fingerprint;
  const char* plugin_name;
  const char* description;
};

// Exported as "pnlidar_plugin_register_v1". Returns the number of problems reported.
using PluginRegisterFn = int(Registrar*) noexcept;

// The framework's own values, to compare a manifest against.
PNLIDAR_API const char* framework_build_fingerprint();

}  // namespace pnlidar

#define PNLIDAR_DETAIL_CAT2(a, b) a##b
#define PNLIDAR_DETAIL_CAT(a, b) PNLIDAR_DETAIL_CAT2(a, b)

#if defined(PNLIDAR_PLUGIN_MODULE)
#define PNLIDAR_DETAIL_EXPORTS(NAME, DESCRIPTION)                                          \
  namespace pnlidar_plugin_exports {                                                       \
  static const ::pnlidar::PluginManifest manifest = {                                      \
      PNLIDAR_PLUGIN_ABI_VERSION, PNLIDAR_VERSION_STRING, PNLIDAR_BUILD_FINGERPRINT, #NAME, \
      DESCRIPTION};                                                                        \
  static int register_stages(::pnlidar::Registrar* registrar) noexcept {                   \
    return PNLIDAR_DETAIL_CAT(pnlidar_register_, NAME)(*registrar);                        \
  }                                                                                        \
  }                                                                                        \
  BOOST_DLL_ALIAS(pnlidar_plugin_exports::manifest, pnlidar_plugin_manifest_v1)           \
  BOOST_DLL_ALIAS(pnlidar_plugin_exports::register_stages, pnlidar_plugin_register_v1)
#else
#define PNLIDAR_DETAIL_EXPORTS(NAME, DESCRIPTION)
#endif

// Defines the plugin NAME: its manifest, its exported registration function, and an
// ordinary C++ function pnlidar_register_NAME(Registrar&) for linking it in statically.
// The braces that follow are the body; `registrar` is in scope there.
#define PNLIDAR_PLUGIN(NAME, DESCRIPTION)                                                    \
  static void PNLIDAR_DETAIL_CAT(pnlidar_plugin_body_, NAME)(::pnlidar::Registrar & registrar); \
  int PNLIDAR_DETAIL_CAT(pnlidar_register_, NAME)(::pnlidar::Registrar & registrar) noexcept;   \
  int PNLIDAR_DETAIL_CAT(pnlidar_register_, NAME)(::pnlidar::Registrar & registrar) noexcept {  \
    ::pnlidar::detail::Outcome o =                                                           \
        ::pnlidar::detail::guard([&] { PNLIDAR_DETAIL_CAT(pnlidar_plugin_body_, NAME)(registrar); }); \
    if (!o.ok) {                                                                             \
      registrar.error("registration failed: " + o.message);                                  \
      return 1;                                                                              \
    }                                                                                        \
    return 0;                                                                                \
  }                                                                                          \
  PNLIDAR_DETAIL_EXPORTS(NAME, DESCRIPTION)                                                  \
  static void PNLIDAR_DETAIL_CAT(pnlidar_plugin_body_, NAME)(::pnlidar::Registrar & registrar)
