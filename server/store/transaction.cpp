#include "store/transaction.h"

namespace affmap::store::internal {

Transaction::~Transaction() {
  if (open_ && connection_.InTransaction()) connection_.Exec("ROLLBACK").ok();
}

Status Transaction::Begin() {
  Status status = connection_.Exec(kind_ == Kind::kWrite ? "BEGIN IMMEDIATE" : "BEGIN");
  open_ = status.ok();
  return status;
}

Status Transaction::Commit() {
  Status status = connection_.Exec("COMMIT");
  if (status.ok()) open_ = false;
  return status;
}

}  // namespace affmap::store::internal
