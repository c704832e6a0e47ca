import type { FullResult, Reporter, TestCase, TestResult } from '@playwright/test/reporter';

// Prints one plain closing line, "tests: N passed, N failed, N skipped, N known gaps", that CI
// logs and people can read at a glance whatever reporter runs beside it. A known gap is a test
// marked test.fail() that failed as expected (a bound the code does not meet yet, named in its
// issue): it is not a failure of the run, and it is not a pass either.
export default class SummaryReporter implements Reporter {
  private passed = 0;
  private failed = 0;
  private skipped = 0;
  private gaps = 0;

  onTestEnd(test: TestCase, result: TestResult): void {
    if (result.retry < test.retries && result.status !== 'passed' && result.status !== 'skipped') return;
    if (result.status === 'skipped') this.skipped++;
    else if (test.expectedStatus === 'failed') {
      // Failing as expected is the known gap; passing is a failure of the mark (the gap closed).
      if (result.status === 'failed') this.gaps++;
      else this.failed++;
    } else if (result.status === 'passed') this.passed++;
    else this.failed++;
  }

  onEnd(result: FullResult): void {
    const s = Math.round(result.duration / 1000);
    console.log(`tests took ${Math.floor(s / 60)} min ${s % 60} s`);
    console.log(`tests: ${this.passed} passed, ${this.failed} failed, ${this.skipped} skipped, ${this.gaps} known gaps`);
  }
}
