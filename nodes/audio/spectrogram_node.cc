// audio.Spectrogram: log-power spectrogram of each Audio packet
// (nodes/audio/spectrogram.h), one Spectrogram packet per input, same metadata.
#include <optional>

#include "engine/registry.h"
#include "nodes/audio/spectrogram.h"
#include "nodes/data/signals.h"
#include "nodes/data/signals_node_util.h"

namespace grounded::audio {

class SpectrogramNode : public Node {
 public:
  static Contract contract() {
    return Contract("audio.Spectrogram", "Log-power spectrogram of each audio packet (thesis: 33 bins, 26.6 ms, 10 ms)")
        .input("audio", "Audio", "mono audio, one packet per interaction")
        .output("spectrogram", "Spectrogram", "bins x frames, same metadata as the audio")
        .param_int("bins", 33, "frequency bins", 2, 65536)
        .param_float("window_ms", 26.6, "DFT window length (ms)", 0.0)
        .param_float("hop_ms", 10.0, "time between columns (ms)", 0.0)
        .param_enum("window", {"hamming", "hann", "rectangular"}, "hamming", "window function")
        .param_enum("mode", {"fold64", "bands"}, "fold64",
                    "fold64: the lab's frame folded into a 2(bins-1)-point FFT; bands: zero-padded FFT averaged "
                    "onto equal-width bands")
        .param_float("input_scale", 32768.0, "samples are multiplied by this first (16-bit integer scale)", 0.0)
        .param_float("power_floor", 1.0, "feature = ln(max(power, power_floor))", 0.0);
  }

  Status process(Context& ctx) override {
    const auto& audio = ctx.input<data::Audio>("audio");
    const auto& meta = ctx.packet("audio").meta();
    return data::guarded(ctx, data::item_name(meta, count_++), [&]() -> Status {
      // The FFT plan depends on the rate only: keep it while the rate holds.
      if (!transform_ || rate_ != audio.sample_rate) {
        SpectrogramOptions o;
        o.bins = ctx.param<int>("bins");
        o.window_ms = ctx.param<double>("window_ms");
        o.hop_ms = ctx.param<double>("hop_ms");
        o.window = parse_window(ctx.param<std::string>("window"));
        o.mode = parse_mode(ctx.param<std::string>("mode"));
        o.input_scale = ctx.param<double>("input_scale");
        o.power_floor = ctx.param<double>("power_floor");
        transform_.emplace(audio.sample_rate, o);
        rate_ = audio.sample_rate;
      }
      data::Spectrogram out;
      out.values = transform_->compute(audio.samples);
      for (Eigen::Index b = 0; b < out.values.rows(); ++b) out.bin_hz.push_back(transform_->bin_frequency(int(b)));
      out.hop_s = transform_->hop() / audio.sample_rate;
      ctx.emit("spectrogram", std::move(out));
      return {};
    });
  }

 private:
  std::optional<Spectrogram> transform_;
  double rate_ = 0.0;
  size_t count_ = 0;
};
GROUNDED_REGISTER_NODE(SpectrogramNode);

}  // namespace grounded::audio
