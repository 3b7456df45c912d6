// percept-store-postgresql.so: the PostgreSQL store, dlopen'ed by open_store only when a
// postgresql:// location comes, so that percept-server maps libpq only then (docs/architecture.md,
// "How verbs are loaded"). Its percept symbols (register_store_scheme, the log, the time helpers)
// are those of the executable that loads it: one registry, one log level.
#include "postgres_store.hpp"

extern "C" __attribute__((visibility("default"))) void percept_store_postgresql_register() {
  percept::server::register_postgres_store();
}
