// Log-power spectrogram of a mono signal (thesis §5.2.3: "a Discrete Fourier
// Transform which takes a 44.1 KHz audio sample and converts it to a 33 bin
// spectrogram ... the DFT window length was 26.6 ms, computed every 10 ms").
//
// Two modes, because the thesis does not say how 33 bins come out of a
// 26.6 ms window (1173 samples at 44.1 kHz):
//
//  * Mode::kFold64 — the Stoytchev lab's front end (Sinapov's public AudioFFT
//    code on Sphinx-4, reference/algorithms.md §4.3): the frame is windowed,
//    then folded (summed modulo) into nfft = 2·(bins−1) = 64 points, a
//    64-point FFT gives bins = 33 power values P_k, feature = ln(max(P_k, floor)).
//    Bin k is centred on k·fs/nfft (689 Hz apart at 44.1 kHz). Folding samples
//    the frame's DTFT at those frequencies exactly, so it keeps the window's
//    frequency resolution at the bin centres but aliases in time: a tone more
//    than about 2·fs/L (75 Hz for a 26.6 ms Hamming window) from every bin
//    centre falls into window sidelobes, and its energy may land in a
//    neighbouring bin at a low level. That is the lab's behaviour, kept.
//  * Mode::kBands — a plain alternative: the windowed frame is zero-padded to
//    the next power of two N ≥ frame length, its N/2+1 power values are
//    resampled onto `bins` equal-width bands covering [0, fs/2] (each band is
//    the overlap-weighted mean of the FFT bins it covers, an FFT bin k
//    spanning [k−½, k+½)·fs/N clipped to [0, fs/2]), feature = ln(max(P, floor)).
//    Band b spans [b, b+1)·(fs/2)/bins.
//
// Framing (both modes): frame length L = floor(fs·window_ms/1000) samples,
// hop H = floor(fs·hop_ms/1000) (Sinapov's (int) truncation); frame j covers
// samples [j·H, j·H + L); only whole frames are produced, so a signal shorter
// than L gives zero columns. Samples are multiplied by `input_scale` first
// (default 32768: Sphinx-4 works on raw 16-bit integers, and the floor of 1
// then reproduces its max(ln P, 0)).
//
// Output: bins × frames, column j = spectrogram column p_j (thesis notation).
// Determinism: FFTW plans are made with FFTW_ESTIMATE, which picks the same
// algorithm on every run, so equal inputs give bit-identical outputs.
// Thread-safety: a Spectrogram object is not shareable between threads; any
// number of objects may be used concurrently (plan creation is serialised
// internally, as FFTW requires).
#pragma once

#include <Eigen/Core>

#include <memory>
#include <span>
#include <string>

namespace grounded::audio {

enum class Mode { kFold64, kBands };
enum class Window { kHamming, kHann, kRectangular };

struct SpectrogramOptions {
  int bins = 33;              // number of frequency bins (thesis: 33)
  double window_ms = 26.6;    // DFT window length (thesis: 26.6 ms)
  double hop_ms = 10.0;       // column spacing (thesis: every 10 ms)
  Mode mode = Mode::kFold64;  // see the header comment
  Window window = Window::kHamming;  // Hamming: Sphinx-4's raised cosine, alpha 0.46
  double input_scale = 32768.0;      // applied to samples before the FFT
  double power_floor = 1.0;          // feature = ln(max(P, power_floor)); > 0
};

Mode parse_mode(const std::string& name);      // "fold64" | "bands"
Window parse_window(const std::string& name);  // "hamming" | "hann" | "rectangular"

// Reusable transform for one sample rate: holds the FFT plan and buffers.
class Spectrogram {
 public:
  // Throws std::invalid_argument for a non-positive rate, bins < 2, a window
  // shorter than 2 samples (or, in fold64 mode, shorter than 2·(bins−1)),
  // a hop under one sample, or power_floor <= 0.
  Spectrogram(double sample_rate, const SpectrogramOptions& options = {});
  ~Spectrogram();
  Spectrogram(const Spectrogram&) = delete;
  Spectrogram& operator=(const Spectrogram&) = delete;
  Spectrogram(Spectrogram&&) noexcept;
  Spectrogram& operator=(Spectrogram&&) noexcept;

  int frame_length() const;  // L, samples per window
  int hop() const;           // H, samples between columns
  int fft_size() const;      // 64 in fold64 mode, N in bands mode
  std::int64_t columns(std::int64_t samples) const;
  // Centre frequency (Hz) of output bin b.
  double bin_frequency(int b) const;

  // Throws std::invalid_argument naming the first non-finite sample.
  Eigen::MatrixXd compute(std::span<const float> samples);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-shot convenience: Spectrogram(sample_rate, options).compute(samples).
Eigen::MatrixXd spectrogram(std::span<const float> samples, double sample_rate,
                            const SpectrogramOptions& options = {});

}  // namespace grounded::audio
