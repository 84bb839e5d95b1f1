# Tests of refmodel/: the encoder model against double precision and against independent
# statements of its behaviour.
nf_add_gtest(test_refmodel_encoder SOURCES encoder_accuracy_test.cpp encoder_model_test.cpp
             LIBS nf::refmodel)
