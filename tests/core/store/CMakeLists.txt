wirecal_add_test(test_store core.store
  SOURCES StoreTest.cpp
  LIBS WireCal::store Qt6::Sql)
