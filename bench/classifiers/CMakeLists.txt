# Classifier speed on one core: P(human) for a scan of 50 clusters x 71 features, the SVM's
# dense predictor against LIBSVM's svm_predict_probability, the random forest's flat walk
# against OpenCV's getVotes, and the cost of a training round.
#   taskset -c 1 build/bin/classifiers_bench
if(TARGET pnlidar_svm_core AND TARGET pnlidar_random_trees_core)
  add_executable(classifiers_bench classifiers_bench.cpp)
  target_link_libraries(classifiers_bench PRIVATE
    pnlidar::svm_core pnlidar::random_trees_core pnlidar::classifier_core pnlidar::classifier_testing
    benchmark::benchmark)
else()
  message(STATUS "pnlidar: classifiers_bench needs classifiers/svm and classifiers/random_trees; not built")
endif()
