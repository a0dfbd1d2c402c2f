wirecal_add_test(test_store core.store
  SOURCES StoreTest.cpp StoreEditorTest.cpp
  LIBS WireCal::store WireCal::test_support Qt6::Sql)
