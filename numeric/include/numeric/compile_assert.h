#ifndef AFODRIVE_NUMERIC_COMPILE_ASSERT_H
#define AFODRIVE_NUMERIC_COMPILE_ASSERT_H
// C++03 has no static_assert. AFO_COMPILE_ASSERT(cond, name) declares an array type whose size is
// negative when cond is false, so the build fails on the line that states the assumption.
#define AFO_COMPILE_ASSERT_JOIN2(a, b) a##b
#define AFO_COMPILE_ASSERT_JOIN(a, b) AFO_COMPILE_ASSERT_JOIN2(a, b)
#define AFO_COMPILE_ASSERT(cond, name) \
  typedef char AFO_COMPILE_ASSERT_JOIN(afo_assert_##name##_, __LINE__)[(cond) ? 1 : -1]
#endif
