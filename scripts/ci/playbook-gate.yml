# Example GitHub Actions job: gate a pull request that changes playbooks/ on an A/B comparison
# against the base branch. Copy to .github/workflows/ to use it.
name: playbook-gate
on:
  pull_request:
    paths: ["playbooks/**"]
jobs:
  gate:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - name: Base branch's playbooks beside the change
        run: |
          apt-get update -qq && apt-get install -y -qq git
          git config --global --add safe.directory "$PWD"
          git fetch origin "${{ github.base_ref }}" --depth 1
          mkdir -p /tmp/base && git --work-tree=/tmp/base checkout FETCH_HEAD -- playbooks
      - name: A/B gate (fails when the change plays significantly worse)
        run: scripts/ci/playbook_gate.sh /tmp/base/playbooks/teams/cmdragons.json playbooks/teams/cmdragons.json 1-10
      - name: Test report
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: runs/ci/playbook-gate/junit.xml
