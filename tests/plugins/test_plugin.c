/* A tiny feature plugin for the plugin host's tests. Compile definitions make it broken in one
 * way each, or a classifier (see CMakeLists.txt):
 *   TP_NAME "x"         the descriptor's name (default "good_features")
 *   TP_ABI_MAJOR, TP_ABI_MINOR   the declared ABI (default the SDK's)
 *   TP_KIND n           the declared kind (default AFFMAP_PLUGIN_FEATURES)
 *   TP_CREATE_FAILS     create returns NULL with a message
 *   TP_NULL_VTABLE      no features vtable
 *   TP_NULL_COMPUTE     a features vtable without compute
 *   TP_NULL_DESCRIPTOR  the entry point returns NULL
 *   TP_NO_ENTRY         exports another symbol instead of affmap_plugin_v1
 *   TP_CLASSIFIER       a classifier instead: it fits two rows (the service's trial fit of the
 *                       options) and refuses more, so a training job fails late, at its fit
 * Plain C with file-static data only, so dlclose really unloads it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sdk/affmap_plugin.h"

#ifndef TP_NAME
#define TP_NAME "good_features"
#endif
#ifndef TP_ABI_MAJOR
#define TP_ABI_MAJOR AFFMAP_ABI_MAJOR
#endif
#ifndef TP_ABI_MINOR
#define TP_ABI_MINOR AFFMAP_ABI_MINOR
#endif
#ifndef TP_KIND
#define TP_KIND AFFMAP_PLUGIN_FEATURES
#endif

#define TP_EXPORT __attribute__((visibility("default")))
/* Each variant uses only some of the pieces below. */
#define TP_UNUSED __attribute__((unused))

TP_UNUSED static const char* const kFeatureNames[] = {"test_alpha", "test_beta"};
TP_UNUSED static int instance_tag;

TP_UNUSED static void write_error(affmap_error* err, const char* message) {
  if (err == NULL || err->text == NULL || err->capacity == 0) return;
  strncpy(err->text, message, err->capacity - 1);
  err->text[err->capacity - 1] = '\0';
}

static void* create(const char* config_json, affmap_error* err) {
  (void)config_json;
#ifdef TP_CREATE_FAILS
  write_error(err, "test plugin refuses to start");
  return NULL;
#else
  (void)err;
  return &instance_tag;
#endif
}

static void destroy(void* self) { (void)self; }

TP_UNUSED static size_t num_features(void* self) {
  (void)self;
  return sizeof(kFeatureNames) / sizeof(kFeatureNames[0]);
}

TP_UNUSED static const char* feature_name(void* self, size_t i) {
  return i < num_features(self) ? kFeatureNames[i] : NULL;
}

TP_UNUSED static int compute(void* self, const affmap_segmented_view* view, float* out,
                             affmap_error* err) {
  size_t count = view->num_segments * num_features(self);
  (void)err;
  for (size_t i = 0; i < count; ++i) out[i] = 1.0f;
  return 0;
}

#ifdef TP_NULL_COMPUTE
TP_UNUSED static const affmap_feature_vtable kVtable = {&num_features, &feature_name, NULL};
#else
TP_UNUSED static const affmap_feature_vtable kVtable = {&num_features, &feature_name, &compute};
#endif

#ifdef TP_NULL_VTABLE
#define TP_VTABLE NULL
#else
#define TP_VTABLE (&kVtable)
#endif

/* The labels a classifier writes per row: the host's six. */
#define TP_NUM_LABELS 6

TP_UNUSED static int load(void* self, const char* model_json, affmap_error* err) {
  (void)self;
  (void)model_json;
  (void)err;
  return 0;
}

TP_UNUSED static int train(void* self, const float* features, const uint8_t* targets, size_t rows,
                           size_t cols, size_t num_labels, const char* options_json,
                           char** model_json_out, affmap_error* err) {
  (void)self;
  (void)features;
  (void)targets;
  (void)cols;
  (void)num_labels;
  (void)options_json;
  if (rows > 2) {
    char message[96];
    snprintf(message, sizeof message, "test classifier refuses to fit %zu rows", rows);
    write_error(err, message);
    return 1;
  }
  *model_json_out = malloc(3);
  if (*model_json_out == NULL) {
    write_error(err, "test classifier is out of memory");
    return 1;
  }
  memcpy(*model_json_out, "{}", 3);
  return 0;
}

TP_UNUSED static int predict(void* self, const float* features, size_t rows, size_t cols,
                             float* out, affmap_error* err) {
  (void)self;
  (void)features;
  (void)cols;
  (void)err;
  for (size_t i = 0; i < rows * TP_NUM_LABELS; ++i) out[i] = 0.5f;
  return 0;
}

TP_UNUSED static void free_string(void* self, char* text) {
  (void)self;
  free(text);
}

TP_UNUSED static const affmap_classifier_vtable kClassifierVtable = {&load, &train, &predict,
                                                                     &free_string};

#ifdef TP_CLASSIFIER
TP_UNUSED static const affmap_plugin_descriptor kDescriptor = {
    TP_ABI_MAJOR, TP_ABI_MINOR, AFFMAP_PLUGIN_CLASSIFIER, TP_NAME, "0.1.0", &create,
    &destroy,     NULL,         &kClassifierVtable};
#else
TP_UNUSED static const affmap_plugin_descriptor kDescriptor = {
    TP_ABI_MAJOR, TP_ABI_MINOR, (affmap_plugin_kind)(TP_KIND), TP_NAME, "0.1.0", &create, &destroy,
    TP_VTABLE,    NULL};
#endif

#ifdef TP_NO_ENTRY
TP_EXPORT const affmap_plugin_descriptor* affmap_plugin_v0(void) { return &kDescriptor; }
#elif defined(TP_NULL_DESCRIPTOR)
TP_EXPORT const affmap_plugin_descriptor* affmap_plugin_v1(void) { return NULL; }
#else
TP_EXPORT const affmap_plugin_descriptor* affmap_plugin_v1(void) { return &kDescriptor; }
#endif
