// Queries on the models and jobs tables.
#pragma once

#include <string>
#include <vector>

#include "store/sqlite_connection.h"
#include "store/store.h"

namespace affmap::store::internal {

/// Inserts a model (created_at defaults to now); when active, deactivates every other first.
Result<int64_t> WriteModel(Connection& connection, const ModelRecord& model);
/// One model with its model_json, or kNotFound.
Result<ModelRecord> ReadModel(Connection& connection, int64_t id);
/// Every model without model_json, id ascending.
Result<std::vector<ModelRecord>> ReadModels(Connection& connection);
/// Makes one model the only active one; kNotFound when it does not exist.
Status ActivateModel(Connection& connection, int64_t id);
/// The active model's id, or kNotFound.
Result<int64_t> ReadActiveModelId(Connection& connection);

/// Inserts a job (times default to now).
Result<int64_t> WriteJob(Connection& connection, const JobRecord& job);
/// Updates state, progress, message, result, error and updated_at of job.id.
Status RewriteJob(Connection& connection, const JobRecord& job);
/// One job, or kNotFound.
Result<JobRecord> ReadJob(Connection& connection, int64_t id);
/// Fails every queued or running job as interrupted, at the given time.
Status FailUnfinished(Connection& connection, const std::string& at);

}  // namespace affmap::store::internal
