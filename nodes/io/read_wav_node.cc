// io.ReadWav: WAV files (integer PCM, via libsndfile) as Audio packets, one
// per file, in the order given; the channel average when a file is not mono.
#include <algorithm>
#include <filesystem>

#include "engine/registry.h"
#include "nodes/audio/wav.h"
#include "nodes/data/signals.h"
#include "nodes/data/signals_node_util.h"

namespace grounded::io {

class ReadWavNode : public Node {
 public:
  static Contract contract() {
    return Contract("io.ReadWav",
                    "Reads integer-PCM WAV files as Audio packets (mono mix); rejects truncated or non-PCM files")
        .output("audio", "Audio", "one packet per file, with the interaction in its metadata")
        .param_string("path", "", "one WAV file (relative paths are relative to the graph file)")
        .param_list("paths", ParamKind::StringList, nlohmann::json::array(), "several WAV files, read in order")
        .param_string("object", "",
                      "object of the interactions (trials count up from 'trial'); empty: from each file name, "
                      "<object>_<trial>.wav, or the whole stem as object with trial 0")
        .param_int("trial", -1, "with 'object': trial of the first file (the next ones count up); -1: 0", -1, 1e9)
        .param_string("behaviour", "", "behaviour recorded (metadata)")
        .check_params([](const nlohmann::json& params, const ParamCheckEnv& env) {
          std::vector<ParamProblem> out;
          const auto path = params.at("path").get<std::string>();
          const auto paths = params.at("paths").get<std::vector<std::string>>();
          if (path.empty() && paths.empty()) out.push_back({"path", "give a WAV file in 'path' or a list in 'paths'"});
          const auto missing = [&](const std::string& p) { return !std::filesystem::exists(env.input_path(p)); };
          if (!path.empty() && missing(path)) out.push_back({"path", "no file " + env.input_path(path).string()});
          for (const auto& p : paths)
            if (missing(p)) out.push_back({"paths", "no file " + env.input_path(p).string()});
          return out;
        });
  }

  Status open(Context& ctx) override {
    if (!ctx.param<std::string>("path").empty()) paths_.push_back(ctx.param<std::string>("path"));
    for (const auto& p : ctx.param<std::vector<std::string>>("paths")) paths_.push_back(p);
    return {};
  }

  Status process(Context& ctx) override {
    const std::string& given = paths_[next_];
    Metadata meta;
    meta.modality = "audio";
    meta.behaviour = ctx.param<std::string>("behaviour");
    meta.object = ctx.param<std::string>("object");
    const int64_t first = std::max<int64_t>(ctx.param<int64_t>("trial"), 0);
    if (meta.object.empty()) {
      // "<object>_<trial>.wav" names both; any other stem is the object, trial 0.
      const std::string stem = std::filesystem::path(given).stem().string();
      const auto cut = stem.rfind('_');
      const bool numbered = cut != std::string::npos && cut > 0 && cut + 1 < stem.size() && stem.size() - cut < 10 &&
                            std::all_of(stem.begin() + long(cut) + 1, stem.end(), [](char c) { return c >= '0' && c <= '9'; });
      meta.object = numbered ? stem.substr(0, cut) : stem;
      meta.trial = numbered ? std::stoll(stem.substr(cut + 1)) : 0;
    } else {
      meta.trial = first + int64_t(next_);
    }
    const auto path = ctx.input_path(given).string();
    return data::guarded(ctx, "", [&]() -> Status {
      const audio::WavAudio wav = audio::read_wav(path);
      ctx.emit("audio", data::Audio{double(wav.sample_rate), wav.mono()}, std::make_shared<const Metadata>(meta));
      if (++next_ == paths_.size()) ctx.stop();
      return {};
    });
  }

 private:
  std::vector<std::string> paths_;
  size_t next_ = 0;
};
GROUNDED_REGISTER_NODE(ReadWavNode);

}  // namespace grounded::io
