# Chapter 5 audio front end for one behaviour: the microphone's recording of each interaction
# -> spectrogram, 33 bins, 26.6 ms windows every 10 ms (thesis §5.3.3).
params: {behaviour: drop_block}
nodes:
  - id: spectrogram_${behaviour}
    type: audio.Spectrogram
    params: {bins: 33, window_ms: 26.6, hop_ms: 10}
    inputs: {audio: {stream: audio, where: {behaviour: "${behaviour}"}}}
    outputs: {spectrogram: "columns_${behaviour}_audio"}
