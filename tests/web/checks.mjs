// The page tests' one way to report (browser_test.mjs, touch_test.mjs): every check prints "ok" or
// "FAIL" with what it checked; failed() is how many failed, the script's exit code follows it.
let failures = 0;

export function check(ok, what, detail = "") {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}${detail ? ": " + detail : ""}`);
  if (!ok) failures++;
  return ok;
}

export const failed = () => failures;

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
