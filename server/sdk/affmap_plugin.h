/* affmap plugin ABI, version 1. The only header a plugin includes: plain C, no PCL, Eigen or
 * JSON library types cross it. A plugin library exports one function, affmap_plugin_v1, that
 * returns its descriptor. Errors are a non-zero return plus a message written to err. */
#ifndef AFFMAP_SDK_AFFMAP_PLUGIN_H_
#define AFFMAP_SDK_AFFMAP_PLUGIN_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** ABI major: the host refuses plugins with another major. */
#define AFFMAP_ABI_MAJOR 1
/** ABI minor: the host refuses plugins newer than itself. */
#define AFFMAP_ABI_MINOR 0

/** What a plugin provides. */
typedef enum { AFFMAP_PLUGIN_FEATURES = 1, AFFMAP_PLUGIN_CLASSIFIER = 2 } affmap_plugin_kind;

/** A caller-owned buffer for an error message (always NUL-terminated by the plugin). */
typedef struct {
  char* text;
  size_t capacity;
} affmap_error;

/** One segmented view, every array in the robot base frame (x forward, y left, z up, metres).
 * Segment s owns points segment_points[segment_offsets[s] .. segment_offsets[s+1]). */
typedef struct {
  const float* xyz_base;        /**< 3 floats per point */
  const float* normal_base;     /**< 3 floats per point (unit), or NULL */
  const uint32_t* rgb;          /**< 0x00RRGGBB per point, or NULL when the cloud has no colour */
  size_t num_points;
  const uint32_t* segment_offsets; /**< num_segments + 1 entries */
  const uint32_t* segment_points;  /**< point indices, grouped by segment */
  size_t num_segments;
  const float* sensor_origin_base; /**< 3 floats: the sensor's position in the base frame */
  const char* robot_profile_json;  /**< the robot profile (the spec's key names) */
} affmap_segmented_view;

/** A feature plugin: computes a fixed number of named features per segment. */
typedef struct {
  /** Number of features it writes per segment. */
  size_t (*num_features)(void* self);
  /** Name of feature i (stable, snake_case, owned by the plugin). */
  const char* (*feature_name)(void* self, size_t i);
  /** Writes num_segments x num_features floats, row-major, into out. 0 on success. */
  int (*compute)(void* self, const affmap_segmented_view* view, float* out, affmap_error* err);
} affmap_feature_vtable;

/** A classifier plugin: probabilities of num_labels labels from a feature row. */
typedef struct {
  /** Loads a model (JSON text, the plugin's own "parameters" object). 0 on success. */
  int (*load)(void* self, const char* model_json, affmap_error* err);
  /** Fits on rows x cols features and rows x num_labels 0/1 targets; options is JSON text.
   * On success *model_json_out is a malloc'ed JSON text (the "parameters" object) the caller
   * frees with free_string, and the model is also loaded. */
  int (*train)(void* self, const float* features, const uint8_t* targets, size_t rows,
               size_t cols, size_t num_labels, const char* options_json, char** model_json_out,
               affmap_error* err);
  /** Writes rows x num_labels probabilities for rows x cols features. 0 on success. */
  int (*predict)(void* self, const float* features, size_t rows, size_t cols, float* out,
                 affmap_error* err);
  /** Frees a string this plugin returned. */
  void (*free_string)(void* self, char* text);
} affmap_classifier_vtable;

/** What affmap_plugin_v1 returns. Static storage owned by the plugin. */
typedef struct {
  uint32_t abi_major;
  uint32_t abi_minor;
  affmap_plugin_kind kind;
  const char* name;     /**< unique, e.g. "features_paper" */
  const char* version;  /**< the plugin's own version, e.g. "1.0.0" */
  /** Makes an instance from a JSON configuration text; NULL and err on failure. */
  void* (*create)(const char* config_json, affmap_error* err);
  void (*destroy)(void* self);
  const affmap_feature_vtable* features;       /**< set for AFFMAP_PLUGIN_FEATURES */
  const affmap_classifier_vtable* classifier;  /**< set for AFFMAP_PLUGIN_CLASSIFIER */
} affmap_plugin_descriptor;

/** The entry point's type: every plugin library exports one named affmap_plugin_v1. */
typedef const affmap_plugin_descriptor* (*affmap_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* AFFMAP_SDK_AFFMAP_PLUGIN_H_ */
