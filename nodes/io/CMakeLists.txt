# imgcodecs: io.WriteImage writes PNG thumbnails.
grounded_algorithm_library(FAMILY io DEPS grounded_data grounded_opencv_core grounded_opencv_imgcodecs)
