# core/lesson: lessons as data — loading and validating lessons/NN-slug/, the
# parameter paths, the check vocabulary and the equations a lesson text may quote.
add_library(pipelens_lesson STATIC
  lesson.cpp
  lesson_vocabulary.cpp
  predict.cpp
  lesson_texture_paths.cpp
)
target_link_libraries(pipelens_lesson PUBLIC pipelens_scene nlohmann_json::nlohmann_json)

# Running a lesson's task checks and quoted numbers: needs the model engine.
add_library(pipelens_lesson_check STATIC
  lesson_check.cpp
  shader_check.cpp
)
# shader_check.cpp: the learner's pair against a reference on the interpreter.
target_link_libraries(pipelens_lesson_check PUBLIC pipelens_lesson pipelens_model pipelens_model_shaders pipelens_study)
