// Spectrogram: see spectrogram.h. Papers and code followed:
//  * Griffith 2011 §5.2.3 (33 bins, 26.6 ms, 10 ms);
//  * Sinapov et al. 2009 / jsinapov AudioFFT (SoundFFT, RaisedCosineWindower,
//    DiscreteFourierTransform): Hamming alpha 0.46, modulo-64 folding, power
//    spectrum, max(ln P, 0). Departures: no Sphinx-4 zero-padded last frame
//    (only whole frames), and the floor/scale are parameters.
#include "nodes/audio/spectrogram.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace grounded::audio {
namespace {

// FFTW's planner is not thread-safe; execution of distinct plans is.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

std::vector<double> make_window(Window kind, int length) {
  std::vector<double> w(std::size_t(length), 1.0);
  if (kind == Window::kRectangular) return w;
  // Raised cosine: Hamming alpha = 0.46 (Sphinx-4 default), Hann alpha = 0.5.
  const double alpha = kind == Window::kHamming ? 0.46 : 0.5;
  for (int i = 0; i < length; ++i)
    w[std::size_t(i)] = (1.0 - alpha) - alpha * std::cos(2.0 * std::numbers::pi * i / (length - 1));
  return w;
}

int next_pow2(int n) {
  int p = 1;
  while (p < n) p <<= 1;
  return p;
}

struct BandWeight {
  int bin;
  double weight;
};

}  // namespace

Mode parse_mode(const std::string& name) {
  if (name == "fold64") return Mode::kFold64;
  if (name == "bands") return Mode::kBands;
  throw std::invalid_argument("spectrogram: mode '" + name + "' is not one of fold64, bands");
}

Window parse_window(const std::string& name) {
  if (name == "hamming") return Window::kHamming;
  if (name == "hann") return Window::kHann;
  if (name == "rectangular") return Window::kRectangular;
  throw std::invalid_argument("spectrogram: window '" + name + "' is not one of hamming, hann, rectangular");
}

struct Spectrogram::Impl {
  double rate;
  SpectrogramOptions opt;
  int length = 0, hop = 0, nfft = 0;
  std::vector<double> window;
  double* in = nullptr;
  fftw_complex* out = nullptr;
  fftw_plan plan = nullptr;
  std::vector<std::vector<BandWeight>> bands;  // kBands only
  std::vector<double> power;

  ~Impl() {
    std::lock_guard lock(planner_mutex());
    if (plan) fftw_destroy_plan(plan);
    fftw_free(in);
    fftw_free(out);
  }
};

Spectrogram::Spectrogram(double sample_rate, const SpectrogramOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.rate = sample_rate;
  s.opt = options;
  if (!(sample_rate > 0) || !std::isfinite(sample_rate))
    throw std::invalid_argument("spectrogram: sample_rate must be positive, got " + std::to_string(sample_rate));
  if (options.bins < 2) throw std::invalid_argument("spectrogram: bins must be >= 2, got " + std::to_string(options.bins));
  if (!(options.power_floor > 0))
    throw std::invalid_argument("spectrogram: power_floor must be > 0, got " + std::to_string(options.power_floor));
  if (!std::isfinite(options.input_scale))
    throw std::invalid_argument("spectrogram: input_scale must be finite");
  s.length = int(std::floor(sample_rate * options.window_ms / 1000.0));
  s.hop = int(std::floor(sample_rate * options.hop_ms / 1000.0));
  if (!(options.window_ms > 0) || s.length < 2)
    throw std::invalid_argument("spectrogram: window_ms " + std::to_string(options.window_ms) +
                                " gives fewer than 2 samples per window");
  if (!(options.hop_ms > 0) || s.hop < 1)
    throw std::invalid_argument("spectrogram: hop_ms " + std::to_string(options.hop_ms) +
                                " gives less than one sample between columns");
  if (options.mode == Mode::kFold64) {
    s.nfft = 2 * (options.bins - 1);
    if (s.length < s.nfft)
      throw std::invalid_argument("spectrogram: fold64 needs window_ms of at least " + std::to_string(s.nfft) +
                                  " samples for bins " + std::to_string(options.bins));
  } else {
    s.nfft = next_pow2(s.length);
    const int nbins = s.nfft / 2 + 1;
    const double half = s.nfft / 2.0;  // Nyquist in units of FFT bins
    s.bands.resize(std::size_t(options.bins));
    for (int b = 0; b < options.bins; ++b) {
      const double lo = half * b / options.bins, hi = half * (b + 1) / options.bins;
      for (int k = 0; k < nbins; ++k) {
        const double klo = std::max(k - 0.5, 0.0), khi = std::min(k + 0.5, half);
        const double overlap = std::min(hi, khi) - std::max(lo, klo);
        if (overlap > 0) s.bands[std::size_t(b)].push_back({k, overlap});
      }
    }
  }
  s.window = make_window(options.window, s.length);
  s.power.resize(std::size_t(s.nfft / 2 + 1));
  std::lock_guard lock(planner_mutex());
  s.in = fftw_alloc_real(std::size_t(s.nfft));
  s.out = fftw_alloc_complex(std::size_t(s.nfft / 2 + 1));
  s.plan = fftw_plan_dft_r2c_1d(s.nfft, s.in, s.out, FFTW_ESTIMATE);
  if (!s.plan) throw std::runtime_error("spectrogram: FFTW could not plan a transform of size " + std::to_string(s.nfft));
}

Spectrogram::~Spectrogram() = default;
Spectrogram::Spectrogram(Spectrogram&&) noexcept = default;
Spectrogram& Spectrogram::operator=(Spectrogram&&) noexcept = default;

int Spectrogram::frame_length() const { return impl_->length; }
int Spectrogram::hop() const { return impl_->hop; }
int Spectrogram::fft_size() const { return impl_->nfft; }

std::int64_t Spectrogram::columns(std::int64_t samples) const {
  if (samples < impl_->length) return 0;
  return 1 + (samples - impl_->length) / impl_->hop;
}

double Spectrogram::bin_frequency(int b) const {
  const Impl& s = *impl_;
  if (s.opt.mode == Mode::kFold64) return b * s.rate / s.nfft;
  return (b + 0.5) * (s.rate / 2.0) / s.opt.bins;
}

Eigen::MatrixXd Spectrogram::compute(std::span<const float> samples) {
  Impl& s = *impl_;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (!std::isfinite(samples[i]))
      throw std::invalid_argument("spectrogram: non-finite sample at index " + std::to_string(i));
  const std::int64_t ncols = columns(std::int64_t(samples.size()));
  const int bins = s.opt.bins;
  Eigen::MatrixXd result(bins, ncols);
  const double log_floor = std::log(s.opt.power_floor);
  for (std::int64_t j = 0; j < ncols; ++j) {
    const float* frame = samples.data() + j * s.hop;
    std::fill(s.in, s.in + s.nfft, 0.0);
    if (s.opt.mode == Mode::kFold64) {
      for (int i = 0; i < s.length; ++i) s.in[i % s.nfft] += s.opt.input_scale * frame[i] * s.window[std::size_t(i)];
    } else {
      for (int i = 0; i < s.length; ++i) s.in[i] = s.opt.input_scale * frame[i] * s.window[std::size_t(i)];
    }
    fftw_execute(s.plan);
    for (int k = 0; k <= s.nfft / 2; ++k) s.power[std::size_t(k)] = s.out[k][0] * s.out[k][0] + s.out[k][1] * s.out[k][1];
    for (int b = 0; b < bins; ++b) {
      double p;
      if (s.opt.mode == Mode::kFold64) {
        p = s.power[std::size_t(b)];
      } else {
        double sum = 0, wsum = 0;
        for (const BandWeight& w : s.bands[std::size_t(b)]) {
          sum += w.weight * s.power[std::size_t(w.bin)];
          wsum += w.weight;
        }
        p = sum / wsum;
      }
      result(b, j) = p > s.opt.power_floor ? std::log(p) : log_floor;
    }
  }
  return result;
}

Eigen::MatrixXd spectrogram(std::span<const float> samples, double sample_rate, const SpectrogramOptions& options) {
  return Spectrogram(sample_rate, options).compute(samples);
}

}  // namespace grounded::audio
