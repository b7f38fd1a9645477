# The io writers through the graph engine (io.AppendCsv, io.WriteImage; vision.ObjectCrop's
# colour_crop feeding io.WriteImage); PNGs are read back with OpenCV.
grounded_add_test(test_nodes_io_writers
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/writers_test.cc
  LIBS grounded_nodes grounded_engine grounded_opencv_core grounded_opencv_imgproc grounded_opencv_imgcodecs
  LABELS graph)
# The CSV reader and writers directly (nodes/io/csv.h).
grounded_add_test(test_nodes_io_csv SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/csv_test.cc LIBS grounded_nodes LABELS unit)
