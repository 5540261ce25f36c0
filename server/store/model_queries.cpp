#include "store/model_queries.h"

#include <nlohmann/json.hpp>

#include "store/clock.h"

namespace affmap::store::internal {
namespace {

constexpr const char* kModelColumns =
    "id, name, source, metrics_json, created_at, active";  // model_json appended when asked

constexpr const char* kJobColumns =
    "id, kind, state, progress, message, params_json, result_json, error_json, created_at, "
    "updated_at";

Status ModelNotFound(int64_t id) {
  return Status(ErrorCode::kNotFound, "model " + std::to_string(id) + " not found");
}

Status JobNotFound(int64_t id) {
  return Status(ErrorCode::kNotFound, "job " + std::to_string(id) + " not found");
}

ModelRecord ModelFromRow(const Statement& row) {
  ModelRecord model;
  model.id = row.Int(0);
  model.name = row.Text(1);
  model.source = row.Text(2);
  model.metrics_json = row.Text(3);
  model.created_at = row.Text(4);
  model.active = row.Int(5) != 0;
  return model;
}

JobRecord JobFromRow(const Statement& row) {
  JobRecord job;
  job.id = row.Int(0);
  job.kind = row.Text(1);
  job.state = row.Text(2);
  job.progress = row.Real(3);
  job.message = row.Text(4);
  job.params_json = row.Text(5);
  job.result_json = row.Text(6);
  job.error_json = row.Text(7);
  job.created_at = row.Text(8);
  job.updated_at = row.Text(9);
  return job;
}

Status DeactivateModels(Connection& connection) {
  Result<Statement> stmt = connection.Prepare("UPDATE models SET active = 0 WHERE active = 1");
  return stmt.ok() ? stmt->Run() : stmt.status();
}

}  // namespace

Result<int64_t> WriteModel(Connection& connection, const ModelRecord& model) {
  if (model.active) {
    Status status = DeactivateModels(connection);
    if (!status.ok()) return status;
  }
  Result<Statement> stmt = connection.Prepare(
      "INSERT INTO models (name, source, model_json, metrics_json, created_at, active) "
      "VALUES (?, ?, ?, ?, ?, ?)");
  if (!stmt.ok()) return stmt.status();
  stmt->BindText(1, model.name).BindText(2, model.source).BindText(3, model.model_json);
  stmt->BindText(4, model.metrics_json);
  stmt->BindText(5, model.created_at.empty() ? NowRfc3339() : model.created_at);
  stmt->Bind(6, int64_t{model.active ? 1 : 0});
  Status status = stmt->Run();
  if (!status.ok()) return status;
  return connection.LastInsertId();
}

Result<ModelRecord> ReadModel(Connection& connection, int64_t id) {
  Result<Statement> stmt = connection.Prepare(std::string("SELECT ") + kModelColumns +
                                              ", model_json FROM models WHERE id = ?");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, id);
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  if (!row.value()) return ModelNotFound(id);
  ModelRecord model = ModelFromRow(*stmt);
  model.model_json = stmt->Text(6);
  return model;
}

Result<std::vector<ModelRecord>> ReadModels(Connection& connection) {
  Result<Statement> stmt =
      connection.Prepare(std::string("SELECT ") + kModelColumns + " FROM models ORDER BY id");
  if (!stmt.ok()) return stmt.status();
  std::vector<ModelRecord> models;
  while (true) {
    Result<bool> row = stmt->Next();
    if (!row.ok()) return row.status();
    if (!row.value()) return models;
    models.push_back(ModelFromRow(*stmt));
  }
}

Status ActivateModel(Connection& connection, int64_t id) {
  Status status = DeactivateModels(connection);
  if (!status.ok()) return status;
  Result<Statement> stmt = connection.Prepare("UPDATE models SET active = 1 WHERE id = ?");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, id);
  status = stmt->Run();
  if (status.ok() && connection.Changes() == 0) return ModelNotFound(id);
  return status;
}

Result<int64_t> ReadActiveModelId(Connection& connection) {
  Result<Statement> stmt = connection.Prepare("SELECT id FROM models WHERE active = 1");
  if (!stmt.ok()) return stmt.status();
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  if (!row.value()) return Status(ErrorCode::kNotFound, "no active model");
  return stmt->Int(0);
}

Result<int64_t> WriteJob(Connection& connection, const JobRecord& job) {
  Result<Statement> stmt = connection.Prepare(
      "INSERT INTO jobs (kind, state, progress, message, params_json, result_json, error_json, "
      "created_at, updated_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!stmt.ok()) return stmt.status();
  const std::string now = NowRfc3339();
  stmt->BindText(1, job.kind).BindText(2, job.state.empty() ? "queued" : job.state);
  stmt->Bind(3, job.progress).BindText(4, job.message).BindText(5, job.params_json);
  stmt->BindText(6, job.result_json).BindText(7, job.error_json);
  stmt->BindText(8, job.created_at.empty() ? now : job.created_at);
  stmt->BindText(9, job.updated_at.empty() ? now : job.updated_at);
  Status status = stmt->Run();
  if (!status.ok()) return status;
  return connection.LastInsertId();
}

Status RewriteJob(Connection& connection, const JobRecord& job) {
  Result<Statement> stmt = connection.Prepare(
      "UPDATE jobs SET state = ?, progress = ?, message = ?, result_json = ?, error_json = ?, "
      "updated_at = ? WHERE id = ?");
  if (!stmt.ok()) return stmt.status();
  stmt->BindText(1, job.state).Bind(2, job.progress).BindText(3, job.message);
  stmt->BindText(4, job.result_json).BindText(5, job.error_json);
  stmt->BindText(6, job.updated_at.empty() ? NowRfc3339() : job.updated_at).Bind(7, job.id);
  Status status = stmt->Run();
  if (status.ok() && connection.Changes() == 0) return JobNotFound(job.id);
  return status;
}

Result<JobRecord> ReadJob(Connection& connection, int64_t id) {
  Result<Statement> stmt =
      connection.Prepare(std::string("SELECT ") + kJobColumns + " FROM jobs WHERE id = ?");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, id);
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  if (!row.value()) return JobNotFound(id);
  return JobFromRow(*stmt);
}

Status FailUnfinished(Connection& connection, const std::string& at) {
  const std::string message = "interrupted: the server stopped before the job finished";
  const std::string error =
      nlohmann::json{{"code", ErrorCodeName(ErrorCode::kUnavailable)}, {"message", message}}.dump();
  Result<Statement> stmt = connection.Prepare(
      "UPDATE jobs SET state = 'failed', message = ?, error_json = ?, updated_at = ? "
      "WHERE state IN ('queued', 'running')");
  if (!stmt.ok()) return stmt.status();
  stmt->BindText(1, message).BindText(2, error).BindText(3, at.empty() ? NowRfc3339() : at);
  return stmt->Run();
}

}  // namespace affmap::store::internal
