"""The shared corpus of damaged runs.jsonl files (tests/data/damaged-results/): the report's reader
must read each as expected.json says, as the C++ reader does (tests/experiments/
damaged_results_test.cpp)."""
import json
import os
import unittest

from starling_report.results import ReportError, read_run_lines

CORPUS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "damaged-results")


class DamagedResultsCorpus(unittest.TestCase):
    def cases(self):
        names = sorted(n for n in os.listdir(CORPUS) if os.path.isdir(os.path.join(CORPUS, n)))
        self.assertGreaterEqual(len(names), 20)
        return names

    def test_every_case_reads_as_expected(self):
        for name in self.cases():
            with self.subTest(case=name):
                folder = os.path.join(CORPUS, name)
                with open(os.path.join(folder, "expected.json")) as f:
                    expected = json.load(f)
                path = os.path.join(folder, "runs.jsonl")
                if "error_line" in expected:
                    with self.assertRaises(ReportError) as raised:
                        read_run_lines(path)
                    message = str(raised.exception)
                    self.assertIn(f"line {expected['error_line']}", message)
                    self.assertIn("runs.jsonl", message)
                    if "first_line" in expected:
                        self.assertIn(f"first on line {expected['first_line']}", message)
                else:
                    records, torn = read_run_lines(path)
                    self.assertEqual([r["index"] for _, r in records], expected["records"])
                    self.assertEqual(torn, expected["torn"])


if __name__ == "__main__":
    unittest.main()
