// The storage conformance suite (store_conformance.hpp) on the PostgreSQL store, each test on a
// fresh database of the binary's throw-away cluster, opened through open_store: the store is
// the dlopen'ed module percept-store-postgresql.so (so the "postgresql://" selection and the
// module's loading are tested too).
#include "postgres_cluster.hpp"
#include "store_conformance.hpp"

namespace percept::test {
namespace {

std::vector<StoreFactory> postgres_factories() {
  if (postgres_missing()) return {};  // PostgresConformance.ServerIsInstalled says why
  StoreFactory f;
  f.name = "Postgres";
  f.fresh = [] { return fresh_database("conformance"); };
  f.open = [](const std::string& location) { return server::open_store(location); };
  return {f};
}

TEST(PostgresConformance, ServerIsInstalled) {
  if (const auto why = postgres_missing()) GTEST_SKIP() << *why;
}

INSTANTIATE_TEST_SUITE_P(Postgres, StoreConformance, ::testing::ValuesIn(postgres_factories()),
                         StoreConformanceName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(StoreConformance);

}  // namespace
}  // namespace percept::test
