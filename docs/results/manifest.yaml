format: matsmi-results-manifest/5
studies:
  bayes-vs-spiral:
    regenerated_at:
      commit: 735ecf0
      date: '2026-12-20'
      command: python -m studies.regenerate bayes-vs-spiral --update
    steps:
    - command: python -m studies.bayes_vs_spiral --episodes 500 --out docs/results/bayes-vs-spiral/bayes_vs_spiral.json
      under: bayes-vs-spiral
      files:
        bayes_vs_spiral.json: 9b313ee9fe6c6b92 1639 git
  calibration:
    regenerated_at:
      commit: 4a669dc
      date: '2026-12-20'
      command: python -m studies.regenerate calibration --update
    steps:
    - command: python -m studies.calibrate_spiral --episodes 1000 --out docs/results/calibration/calibration.json
      under: calibration
      files:
        calibration.json: d5c531417743dccf 5678 git
  cases:
    regenerated_at:
      commit: b2bbb90
      date: '2026-12-21'
      command: python -m studies.regenerate cases --update
    steps:
    - command: matsmi evaluate --policy all --case piw-new-jersey --episodes 1000 --seed 0 --out docs/results/cases/piw-new-jersey
      under: cases/piw-new-jersey
      files:
        detection_curves.json: e6baf22e62e3d47a 7349 remade
        detection_curves.png: bf19c174be5fad4f 77890 remade
        episodes.csv: b8b671065283503a 347875 remade
        results.json: 590121d8c00fc699 19728 remade
        table.md: 86cb82bb0d014d68 893 git
    - command: python -m studies.case_results piw-new-jersey docs/results/cases/piw-new-jersey
      under: cases
      files:
        piw-new-jersey-summary.json: 8d50abcf16bbdbeb 2623 git
        piw-new-jersey-summary.md: cfcb6912980ad079 1379 git
        piw-new-jersey.png: d55495501c3e230f 74658 git
    - command: matsmi evaluate --policy all --case liferaft-norway --episodes 1000 --seed 0 --out docs/results/cases/liferaft-norway
      under: cases/liferaft-norway
      files:
        detection_curves.json: cf292e93db7e9730 7320 remade
        detection_curves.png: fa24d7b0f9639c2d 84361 remade
        episodes.csv: 2718394d0bf81559 345049 remade
        results.json: a0b505743fcb19c3 19645 remade
        table.md: c4fc6f63a96c4b88 892 git
    - command: python -m studies.case_results liferaft-norway docs/results/cases/liferaft-norway
      under: cases
      files:
        liferaft-norway-summary.json: 1a4a87f1b980f2b8 2556 git
        liferaft-norway-summary.md: f340284b3f73f6d2 1381 git
        liferaft-norway.png: bdb3b75c6072ddab 70875 git
  information-cases:
    regenerated_at:
      commit: 57710fc
      date: '2026-12-21'
      command: python -m studies.regenerate information-cases --update
    steps:
    - command: python -m studies.information --cases liferaft-norway piw-new-jersey --episodes 1000 --seed 7 --out docs/results/information/cases-pinger.json
      under: information
      files:
        cases-pinger.json: 9752f02a85981076 2738 git
  information-cases-currents:
    regenerated_at:
      commit: f082ea3
      date: '2026-12-21'
      command: python -m studies.regenerate information-cases-currents --update
    steps:
    - command: python -m studies.information --cases liferaft-norway piw-new-jersey --case-world measured-currents --episodes 1000 --seed 7 --out docs/results/information/cases-currents.json
      under: information
      files:
        cases-currents.json: 0155606b47d005cb 7677 git
  information-cases-learned:
    regenerated_at:
      commit: 57710fc
      date: '2026-12-21'
      command: python -m studies.regenerate information-cases-learned --update --train
    steps:
    - command: matsmi evaluate --case piw-new-jersey --set pinger_range_m=3000 --set pinger_bearing_noise_deg=10 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/case-pinger-piw-new-jersey-optimized
      under: information/case-pinger-piw-new-jersey-optimized
      files:
        detection_curves.json: 2d3fda80b3299e16 2867 remade
        detection_curves.png: bdcaa49e8e6e8a8e 45351 remade
        episodes.csv: 0d401e3169e11cb3 43806 remade
        results.json: 460da4d564d05b3d 4698 remade
        table.md: e6b99623264efb41 277 remade
    - command: matsmi evaluate --case piw-new-jersey --set pinger_range_m=3000 --set pinger_bearing_noise_deg=10 --policy replan --episodes 1000 --seed 7 --out docs/results/information/case-pinger-piw-new-jersey-replan
      under: information/case-pinger-piw-new-jersey-replan
      files:
        detection_curves.json: 70048181fd03436b 2864 remade
        detection_curves.png: d6b88a2dbed52b75 48031 remade
        episodes.csv: 4929202972debad4 38813 remade
        results.json: eecb59ffd9931877 4707 remade
        table.md: 43415e8ad304cf19 274 remade
    - command: matsmi train --algo mappo --case piw-new-jersey --set pinger_range_m=3000 --set pinger_bearing_noise_deg=10 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-case-pinger-piw-new-jersey-s0
        --set reward=belief --set observe_step_fraction=true --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000
        --set observe_belief_sectors=true --train-set warm_start=replan && matsmi evaluate --policy runs/mappo-case-pinger-piw-new-jersey-s0 --case piw-new-jersey --set pinger_range_m=3000 --set pinger_bearing_noise_deg=10
        --episodes 1000 --seed 7 --out docs/results/information/mappo-case-pinger-piw-new-jersey-s0
      under: information/mappo-case-pinger-piw-new-jersey-s0
      files:
        detection_curves.json: 5e40930fe8713353 2901 remade
        detection_curves.png: 4e8109612a521859 49710 remade
        episodes.csv: 9ea85f3c311b6bc4 76074 remade
        results.json: 0a436eb5e81be9cd 4942 remade
        table.md: c4a1b9ae7733c25d 311 remade
    - command: matsmi evaluate --case liferaft-norway --set pinger_range_m=3000 --set pinger_bearing_noise_deg=10 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/case-pinger-liferaft-norway-optimized
      under: information/case-pinger-liferaft-norway-optimized
      files:
        detection_curves.json: 391a1c69aa2f26b1 2851 remade
        detection_curves.png: bc90864b49b92ad7 47227 remade
        episodes.csv: 27ee9dbd7d753a24 43026 remade
        results.json: ccac949b8a037999 4698 remade
        table.md: be76f1ad4ea8f16d 277 remade
    - command: matsmi evaluate --case liferaft-norway --set pinger_range_m=3000 --set pinger_bearing_noise_deg=10 --policy replan --episodes 1000 --seed 7 --out docs/results/information/case-pinger-liferaft-norway-replan
      under: information/case-pinger-liferaft-norway-replan
      files:
        detection_curves.json: a5e6543c53fc15fa 2854 remade
        detection_curves.png: 71eaed775dbc6025 49082 remade
        episodes.csv: 62a9074922ad1975 38250 remade
        results.json: 31380750f301ce45 4706 remade
        table.md: 5dde5b787c541b5e 274 remade
    - command: matsmi train --algo mappo --case liferaft-norway --set pinger_range_m=3000 --set pinger_bearing_noise_deg=10 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-case-pinger-liferaft-norway-s0
        --set reward=belief --set observe_step_fraction=true --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000
        --set observe_belief_sectors=true --train-set warm_start=replan && matsmi evaluate --policy runs/mappo-case-pinger-liferaft-norway-s0 --case liferaft-norway --set pinger_range_m=3000 --set pinger_bearing_noise_deg=10
        --episodes 1000 --seed 7 --out docs/results/information/mappo-case-pinger-liferaft-norway-s0
      under: information/mappo-case-pinger-liferaft-norway-s0
      files:
        detection_curves.json: 518c7c4c64f4d77d 2885 remade
        detection_curves.png: 52c00ceb40f81753 51945 remade
        episodes.csv: c81922ae62de0156 76285 remade
        results.json: 2a939f00177d3e2d 4935 remade
        table.md: 018be7f89f3f16e2 312 remade
  information-currents:
    regenerated_at:
      commit: 44d1af9
      date: '2026-12-20'
      command: python -m studies.regenerate information-currents --update
    steps:
    - command: python -m studies.information --worlds measured-currents --episodes 1000 --seed 7 --out docs/results/information/measured-currents.json
      under: information
      files:
        measured-currents.json: 76ca7650f8a5fb98 3183 git
  information-currents-ablations:
    regenerated_at:
      commit: e8772ab
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-ablations --update
    steps:
    - command: python -m studies.information --worlds measured-currents --speeds 2 --episodes 1000 --seed 7 --ablations --out docs/results/information/measured-currents-ablations.json
      under: information
      files:
        measured-currents-ablations.json: 4c67994f50127b97 4200 git
  information-currents-heading:
    recorded_at:
      commit: fdce396
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-heading --record-as-is ... (nothing rerun)
    steps:
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-heading-2-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-2-s0 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-2mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-currents-heading-2mps-s0
      files:
        detection_curves.json: dfa9ee1c06457fc1 11276 remade
        detection_curves.png: a3fcebfa05f19a75 53020 remade
        episodes.csv: 75ae16db7b0d4901 68179 remade
        results.json: fe74f44e73b15693 8914 remade
        table.md: ff7272361decfd58 302 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-currents-heading-2-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-2-s1 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-2mps-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-currents-heading-2mps-s1
      files:
        detection_curves.json: c5cf47dd460bdfef 11273 remade
        detection_curves.png: 064d0857ba7ac5c9 52857 remade
        episodes.csv: d22d6091f9785e6d 68216 remade
        results.json: 95ce3f0e2279c9df 8911 remade
        table.md: 745f20cf82dead63 302 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-currents-heading-2-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-2-s2 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-2mps-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-currents-heading-2mps-s2
      files:
        detection_curves.json: 594d97f75fcde56d 11256 remade
        detection_curves.png: 363f239f9f1700d7 52123 remade
        episodes.csv: 9f7b2360cab23212 68274 remade
        results.json: 32ee5961d48acf38 8903 remade
        table.md: 79fbfaf132e50b0b 302 remade
  information-currents-learned:
    regenerated_at:
      commit: 7b181a4
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-learned --update
    steps:
    - command: matsmi evaluate --scenario measured-currents --target-speed 2 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/currents-2mps-optimized
      under: information/currents-2mps-optimized
      files:
        detection_curves.json: 226101f25a114422 11237 remade
        detection_curves.png: ad7e738070dc609c 51583 remade
        episodes.csv: 4760343315b2580c 42541 remade
        results.json: 0f82fc5119871199 8728 remade
        table.md: 1b7e16119a64272c 276 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 2 --policy replan --episodes 1000 --seed 7 --out docs/results/information/currents-2mps-replan
      under: information/currents-2mps-replan
      files:
        detection_curves.json: 3cada5093b72e42c 11243 remade
        detection_curves.png: e8f97f4c06d7d818 50948 remade
        episodes.csv: 9587a5c733944314 38864 remade
        results.json: 292056c36d18eb69 8742 remade
        table.md: 197613c4f20e5a16 273 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-moving-2-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-currents-moving-2-s0 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-2mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-currents-2mps-s0
      files:
        detection_curves.json: 25083927a226a4fc 11262 remade
        detection_curves.png: a11d23a73cd2d737 53924 remade
        episodes.csv: c87cf6074f450f69 67616 remade
        results.json: 53bc71c65ef0d849 8898 remade
        table.md: b8f3a029bb57adc5 301 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-currents-moving-2-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-currents-moving-2-s1 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-2mps-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-currents-2mps-s1
      files:
        detection_curves.json: bc0418b8a80d3d7b 11266 remade
        detection_curves.png: 83009aabfea1e20d 53875 remade
        episodes.csv: 0bee056c1d298181 67563 remade
        results.json: 2c6524b6b22e080c 8903 remade
        table.md: bb74aa5703951e75 301 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-currents-moving-2-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-currents-moving-2-s2 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-2mps-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-currents-2mps-s2
      files:
        detection_curves.json: 919deb0039eda221 11255 remade
        detection_curves.png: 4008443401f59847 53836 remade
        episodes.csv: e3129c29f4bbc971 67566 remade
        results.json: b2d490a1a2013a6e 8901 remade
        table.md: 6cac3ae59ca91754 301 remade
  information-currents-speeds:
    regenerated_at:
      commit: 2d1ebf9
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-speeds --update
    steps:
    - command: matsmi evaluate --scenario measured-currents --target-speed 1 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/currents-1mps-optimized
      under: information/currents-1mps-optimized
      files:
        detection_curves.json: 36994cc34614593e 11215 remade
        detection_curves.png: 16399701b66eee47 51861 remade
        episodes.csv: f122349b5d4fcf99 41424 remade
        results.json: 21a23d43eda4afb1 8700 remade
        table.md: ce53bc972ce81b74 276 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 1 --policy replan --episodes 1000 --seed 7 --out docs/results/information/currents-1mps-replan
      under: information/currents-1mps-replan
      files:
        detection_curves.json: ab7c62f29cf0ed53 11247 remade
        detection_curves.png: af5067f26811f6ba 51495 remade
        episodes.csv: bfece84283cbabbe 38193 remade
        results.json: bbe62b48e66ba909 8758 remade
        table.md: e883896f9b444503 273 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-heading-1-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-1-s0 --scenario measured-currents --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-1mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-currents-heading-1mps-s0
      files:
        detection_curves.json: 3a3c876344a990b1 11256 remade
        detection_curves.png: 83c14a7d775b4383 53998 remade
        episodes.csv: 7707c6afdcd1c09c 67540 remade
        results.json: f77f845cfad6b369 8880 remade
        table.md: 96a6d7bbefc5517d 302 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 3 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/currents-3mps-optimized
      under: information/currents-3mps-optimized
      files:
        detection_curves.json: cb6becc60ed508ce 11246 remade
        detection_curves.png: adcd8eaec09540f8 50430 remade
        episodes.csv: 01917075cf7ddeea 43005 remade
        results.json: d905ec6f54314d67 8725 remade
        table.md: 0bff4a247b9973e9 276 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 3 --policy replan --episodes 1000 --seed 7 --out docs/results/information/currents-3mps-replan
      under: information/currents-3mps-replan
      files:
        detection_curves.json: 2ac2ee78c99efc97 11235 remade
        detection_curves.png: c9f110ee43dfb888 50888 remade
        episodes.csv: 560bd6d7f14ddf47 39397 remade
        results.json: bf48c42f02e93962 8731 remade
        table.md: d01fa25d3b064375 273 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-heading-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-3-s0 --scenario measured-currents --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-3mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-currents-heading-3mps-s0
      files:
        detection_curves.json: f9e071cafa1209b3 11272 remade
        detection_curves.png: c6d890dbd09c7164 52124 remade
        episodes.csv: 942b1c7942af1a31 68686 remade
        results.json: c293aa25d58e3a1d 8902 remade
        table.md: 8a44b0a9b5482da5 302 remade
  information-learned:
    regenerated_at:
      commit: 57710fc
      date: '2026-12-21'
      command: python -m studies.regenerate information-learned --update
    steps:
    - command: matsmi evaluate --scenario pinger --target-speed 1 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/pinger-1mps-optimized
      under: information/pinger-1mps-optimized
      files:
        detection_curves.json: ede6def29a358564 11226 remade
        detection_curves.png: f21eb18180ae8084 50202 remade
        episodes.csv: 0813f1e1e662616a 41888 remade
        results.json: c7af9e7901340087 8657 remade
        table.md: cb985a443b891dc4 276 remade
    - command: matsmi evaluate --scenario pinger --target-speed 1 --policy replan --episodes 1000 --seed 7 --out docs/results/information/pinger-1mps-replan
      under: information/pinger-1mps-replan
      files:
        detection_curves.json: b2a1beefc6957bed 11236 remade
        detection_curves.png: 1dac093c8be77529 51362 remade
        episodes.csv: c63f58625ed7e8f4 37191 remade
        results.json: 06499ce44aca4d62 8659 remade
        table.md: 421b4edc33a9eb6b 269 remade
    - command: matsmi evaluate --scenario pinger --target-speed 3 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/pinger-3mps-optimized
      under: information/pinger-3mps-optimized
      files:
        detection_curves.json: 16e383ac57aca007 11248 remade
        detection_curves.png: c6e0255973c623dc 49213 remade
        episodes.csv: b79d4deda0df035e 43380 remade
        results.json: 1404299c1f9229a1 8681 remade
        table.md: 2b28bac676d9bde9 276 remade
    - command: matsmi evaluate --scenario pinger --target-speed 3 --policy replan --episodes 1000 --seed 7 --out docs/results/information/pinger-3mps-replan
      under: information/pinger-3mps-replan
      files:
        detection_curves.json: febf010b1bb607e2 11241 remade
        detection_curves.png: 9acf5d95889deba4 49627 remade
        episodes.csv: 6867649ce91d662b 38604 remade
        results.json: 64731323dabbe963 8678 remade
        table.md: e0713e2d19a1e6b4 273 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-replan-1-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-1-s0 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-1mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-replan-1mps-s0
      files:
        detection_curves.json: 45e439ae87af3934 11270 remade
        detection_curves.png: ce3dd68387bee6ec 52635 remade
        episodes.csv: 7ec2c4b5f0b0bee3 63410 remade
        results.json: e6191d186e236807 8832 remade
        table.md: e0e8654966f25598 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-replan-1-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-1-s1 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-1mps-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-replan-1mps-s1
      files:
        detection_curves.json: eaee2007ef37c6bd 11273 remade
        detection_curves.png: e1b95b863e76908e 52207 remade
        episodes.csv: 396de602688320a5 63346 remade
        results.json: c4415c52769ee4f5 8838 remade
        table.md: a9b29d63cc7f0a67 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-replan-1-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-1-s2 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-1mps-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-replan-1mps-s2
      files:
        detection_curves.json: eb084ae9eaf90724 11266 remade
        detection_curves.png: 1d7c139cd50926e8 52697 remade
        episodes.csv: ecf81c8c73732bc9 63306 remade
        results.json: 58a23b8df855cd75 8832 remade
        table.md: 77fccf84205203b4 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-replan-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-3-s0 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-3mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-replan-3mps-s0
      files:
        detection_curves.json: e93a248d5c18cef2 11275 remade
        detection_curves.png: 4ae10d4e827b9c63 51242 remade
        episodes.csv: 6114f4b7d8f68356 64907 remade
        results.json: 71773bb59bfd5a45 8834 remade
        table.md: 18fffddf09fd5095 299 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-replan-3-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-3-s1 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-3mps-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-replan-3mps-s1
      files:
        detection_curves.json: f7557e7c1682c61f 11270 remade
        detection_curves.png: 0bf31eb6c055a56a 51197 remade
        episodes.csv: 776e3b76db532307 64913 remade
        results.json: fc6b2807e3f3a343 8863 remade
        table.md: b85367d663913201 299 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-replan-3-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-3-s2 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-3mps-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-replan-3mps-s2
      files:
        detection_curves.json: 22897b288338d5d8 11275 remade
        detection_curves.png: 8f4c6bb1d55620d0 51337 remade
        episodes.csv: a4de46d196405a4d 64922 remade
        results.json: 8ef67415d21ac42c 8835 remade
        table.md: 1fd2b559f8e5e04c 299 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-opt-1-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=optimized && matsmi evaluate
        --policy runs/mappo-pinger-opt-1-s0 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-opt-1mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-opt-1mps-s0
      files:
        detection_curves.json: 2801b765199cdf61 11256 remade
        detection_curves.png: cc42ea9ea2c2ab30 51764 remade
        episodes.csv: e3309cf18e92d41a 61889 remade
        results.json: 23929f61da0520cf 8819 remade
        table.md: a5b61927255b2999 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-opt-1-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=optimized && matsmi evaluate
        --policy runs/mappo-pinger-opt-1-s1 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-opt-1mps-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-opt-1mps-s1
      files:
        detection_curves.json: 3c050caeb9ef1b5f 11267 remade
        detection_curves.png: 4480d858d1c05238 51600 remade
        episodes.csv: e8ea1c2e788e0fe9 61889 remade
        results.json: 02883c8993598283 8834 remade
        table.md: b159a5de17dffa61 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-opt-1-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=optimized && matsmi evaluate
        --policy runs/mappo-pinger-opt-1-s2 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-opt-1mps-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-opt-1mps-s2
      files:
        detection_curves.json: 3df5e6118a6dc513 11261 remade
        detection_curves.png: eb309fe2c9e70e96 51922 remade
        episodes.csv: 82b1f9683a1481d3 61734 remade
        results.json: 166a81e49fbf4835 8824 remade
        table.md: ad0f854c0544338a 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-sectors-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-3-s0 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-3mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-sectors-3mps-s0
      files:
        detection_curves.json: 8382aa8e84ab5893 11279 remade
        detection_curves.png: 111d0db49870c543 51271 remade
        episodes.csv: dadadd595db01414 65797 remade
        results.json: 7008e8c0a0e14506 8848 remade
        table.md: cf8a85af4dc22424 300 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-sectors-3-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-3-s1 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-3mps-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-sectors-3mps-s1
      files:
        detection_curves.json: c22b050875607493 11274 remade
        detection_curves.png: 356e725224fbd57e 50967 remade
        episodes.csv: 8a2454b8a6dca09a 65803 remade
        results.json: e127dbeeeb9c9094 8842 remade
        table.md: b954f0b7bd76fe86 300 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-sectors-3-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-3-s2 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-3mps-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-sectors-3mps-s2
      files:
        detection_curves.json: a876ccd342eaa7dd 10948 remade
        detection_curves.png: 23da01a173c721ab 51379 remade
        episodes.csv: f8e4c206c4d2aeb1 65794 remade
        results.json: 69ed9361848e8ca7 8516 remade
        table.md: 86b5adefd60cc8f6 300 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 400000 --seed 0 --run-dir runs/mappo-pinger-sectors-long-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=50000 --train-set checkpoint_every=10000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-long-3-s0 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-long-3mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: information/mappo-pinger-sectors-long-3mps-s0
      files:
        detection_curves.json: f997c8bd76f1064b 11281 remade
        detection_curves.png: 1a0c7cf32711a49f 51458 remade
        episodes.csv: ac53e481b881d77f 70798 remade
        results.json: 5e9f2dcb2c55383d 8861 remade
        table.md: 34b15b1fd845d195 305 remade
  information-pinger:
    regenerated_at:
      commit: 57710fc
      date: '2026-12-21'
      command: python -m studies.regenerate information-pinger --update
    steps:
    - command: python -m studies.information --worlds pinger --episodes 1000 --seed 7 --ablations --out docs/results/information/pinger.json
      under: information
      files:
        pinger.json: 15b24f95f77f6bc1 7933 git
  information-pinger-shipped:
    regenerated_at:
      commit: fb9a5fb
      date: '2026-12-22'
      command: python -m studies.regenerate information-pinger-shipped --update --train
    steps:
    - command: matsmi evaluate --scenario pinger --target-speed 2 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/pinger-2mps-optimized
      under: information/pinger-2mps-optimized
      files:
        detection_curves.json: 7eb28ad13f1a27f4 11252 remade
        detection_curves.png: b1a8b6539b5f5997 49057 remade
        episodes.csv: 0d2cbd14afab5f1d 42836 remade
        results.json: 36df585b187ed4d6 8707 remade
        table.md: 1aa969c1c2326751 276 remade
    - command: matsmi evaluate --scenario pinger --target-speed 2 --policy replan --episodes 1000 --seed 7 --out docs/results/information/pinger-2mps-replan
      under: information/pinger-2mps-replan
      files:
        detection_curves.json: 7a2393b0d5020d31 11248 remade
        detection_curves.png: 75d308784cbdb43b 50442 remade
        episodes.csv: 2e1a18264600109e 37885 remade
        results.json: d82485b57429563c 8683 remade
        table.md: 424a37719f781347 273 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-shipped-1-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan --train-set warm_rounds=6
        --train-set warm_epochs=20 && matsmi evaluate --policy runs/mappo-pinger-shipped-1-s0 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-shipped-1mps-s0
      under: information/mappo-pinger-shipped-1mps-s0
      files:
        detection_curves.json: c3c1f447e643c7f2 11258 remade
        detection_curves.png: 928d3e54fc3d4097 53519 remade
        episodes.csv: f2b035da5ac777a0 64198 remade
        results.json: e8bd443cf587a733 8866 remade
        table.md: 0f15d1188e57180f 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-shipped-2-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-shipped-2-s0 --scenario pinger --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-shipped-2mps-s0
      under: information/mappo-pinger-shipped-2mps-s0
      files:
        detection_curves.json: b293b771e9688e4b 11275 remade
        detection_curves.png: 622a632a4f1f2c55 52346 remade
        episodes.csv: 06dcce0f2dba255e 64939 remade
        results.json: af113ecb17d54803 8897 remade
        table.md: bc18f2b74bd6d242 300 remade
  information-pinger-shipped-seeds:
    regenerated_at:
      commit: 5ac58d2
      date: '2026-12-22'
      command: python -m studies.regenerate information-pinger-shipped-seeds --update --train
    steps:
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-shipped-1-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan --train-set warm_rounds=6
        --train-set warm_epochs=20 && matsmi evaluate --policy runs/mappo-pinger-shipped-1-s1 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-shipped-1mps-s1
      under: information/mappo-pinger-shipped-1mps-s1
      files:
        detection_curves.json: 0a3a6ea90ce3986f 11263 remade
        detection_curves.png: 183b3af9ff17974c 53133 remade
        episodes.csv: 1c81e62967c4174c 64195 remade
        results.json: 92995607bbf8ecb3 8873 remade
        table.md: a645b7a841a4bcbc 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-shipped-1-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan --train-set warm_rounds=6
        --train-set warm_epochs=20 && matsmi evaluate --policy runs/mappo-pinger-shipped-1-s2 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-shipped-1mps-s2
      under: information/mappo-pinger-shipped-1mps-s2
      files:
        detection_curves.json: 64e0c1cfe4cbf9bc 11264 remade
        detection_curves.png: cd5070145ac179c6 52975 remade
        episodes.csv: 799a2980e5a0ffbe 64193 remade
        results.json: 6bcc4dff2615ca77 8872 remade
        table.md: b7e09789088a99b8 296 remade
  mappo:
    recorded_at:
      commit: '7234622'
      date: '2026-12-20'
      command: python -m studies.regenerate mappo --record-as-is 'needs training' (nothing rerun)
    steps:
    - command: matsmi train --algo mappo --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-warm-1-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-1-s0 --target-speed 1
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-1mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-warm-1mps-s0
      files:
        episodes.csv: 0ad9041f04df82ee 57007 remade
        results.json: 376bc29b69e81671 8289 git
        table.md: 5557f0dbc12d018a 291 git
    - command: matsmi train --algo mappo --target-speed 1 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-warm-1-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-1-s1 --target-speed 1
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-1mps-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-warm-1mps-s1
      files:
        episodes.csv: 7b7c7942eaf87fa3 59924 remade
        results.json: be38ff8878b87579 8474 git
        table.md: 729b70a857d7f0f2 294 git
    - command: matsmi train --algo mappo --target-speed 1 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-warm-1-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-1-s2 --target-speed 1
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-1mps-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-warm-1mps-s2
      files:
        episodes.csv: 718946a36e54003e 60029 remade
        results.json: 8751e09d239738c2 8424 git
        table.md: b4c7aecfd46cc381 294 git
    - command: matsmi train --algo mappo --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-warm-2-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-2-s0 --target-speed 2
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-2mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-warm-2mps-s0
      files:
        episodes.csv: 7425b4a2efeae2b5 60862 remade
        results.json: 796ea6fc98375b19 8459 git
        table.md: 794ffa0cd9d52689 294 git
    - command: matsmi train --algo mappo --target-speed 2 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-warm-2-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-2-s1 --target-speed 2
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-2mps-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-warm-2mps-s1
      files:
        episodes.csv: fdc990302cc8bf33 60922 remade
        results.json: ed183830fc403f2b 8216 git
        table.md: f3eec57afbf7a950 294 git
    - command: matsmi train --algo mappo --target-speed 2 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-warm-2-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-2-s2 --target-speed 2
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-2mps-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-warm-2mps-s2
      files:
        episodes.csv: 568bacdb9ecd3fee 60930 remade
        results.json: dbe0cbb8a46e2510 8453 git
        table.md: 7a7a4e64f18dc00e 294 git
    - command: matsmi train --algo mappo --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-warm-3-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-3-s0 --target-speed 3
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-3mps-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-warm-3mps-s0
      files:
        episodes.csv: 5ca7ebc0d8330a70 61295 remade
        results.json: f0f039f82aeb7de7 8419 git
        table.md: 3d5f2cb34cf7083f 294 git
    - command: matsmi train --algo mappo --target-speed 3 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-warm-3-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-3-s1 --target-speed 3
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-3mps-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-warm-3mps-s1
      files:
        episodes.csv: 0d0d88da297bb9b4 61274 remade
        results.json: a1286eb3de2d9724 8466 git
        table.md: aff865fea0072e07 294 git
    - command: matsmi train --algo mappo --target-speed 3 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-warm-3-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-3-s2 --target-speed 3
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-3mps-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-warm-3mps-s2
      files:
        episodes.csv: 2c17ed4418526175 61286 remade
        results.json: df15cd43b86561e6 8459 git
        table.md: 860f0e8bbae4a7e9 294 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --episodes 2000) --run-dir runs/abl-bc-only && matsmi evaluate --policy runs/abl-bc-only --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/bc-only
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/bc-only
      files:
        episodes.csv: 906cc05c614f0a20 52001 remade
        results.json: c39057e2bdfd8a04 8435 git
        table.md: 1c9608232e533771 286 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set warm_start=none) --run-dir runs/abl-no-warm && matsmi evaluate --policy runs/abl-no-warm --target-speed 1 --episodes 1000 --seed
        0 --out docs/results/mappo-ablations/no-warm
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/no-warm
      files:
        episodes.csv: c2e1daf6d157349a 53028 remade
        results.json: 2e14d737efd7ee91 8440 git
        table.md: 78b7d217cc1e7dfc 286 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set warm_start=none --set observe_step_fraction=false) --run-dir runs/abl-no-step-fraction && matsmi evaluate --policy runs/abl-no-step-fraction
        --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/no-step-fraction
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/no-step-fraction
      files:
        episodes.csv: 7861770b5ba5b0e5 62114 remade
        results.json: 292dd81766969386 8424 git
        table.md: 42b757a7d71ce0b9 295 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set warm_start=spiral) --run-dir runs/abl-warm-spiral && matsmi evaluate --policy runs/abl-warm-spiral --target-speed 1 --episodes
        1000 --seed 0 --out docs/results/mappo-ablations/warm-spiral
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/warm-spiral
      files:
        episodes.csv: 12a71712138fb8a0 54151 remade
        results.json: bf1e39b5e866ab86 8328 git
        table.md: 507eb76c979b0675 288 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --set reward=paper) --run-dir runs/abl-paper-reward && matsmi evaluate --policy runs/abl-paper-reward --target-speed 1 --episodes 1000 --seed
        0 --out docs/results/mappo-ablations/paper-reward
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/paper-reward
      files:
        episodes.csv: bcdf283bebc6610e 56962 remade
        results.json: 692a47f5abca15c6 8458 git
        table.md: f6d2891a39ba1b91 291 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set ppo_gamma=0.95) --run-dir runs/abl-gamma-0.95 && matsmi evaluate --policy runs/abl-gamma-0.95 --target-speed 1 --episodes 1000
        --seed 0 --out docs/results/mappo-ablations/gamma-0.95
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/gamma-0.95
      files:
        episodes.csv: 32f39049923fd053 54929 remade
        results.json: cace382d750367a2 8454 git
        table.md: 6a595b0f90192f62 289 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --algo ippo) --run-dir runs/abl-ippo && matsmi evaluate --policy runs/abl-ippo --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/ippo
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/ippo
      files:
        episodes.csv: 99d4ad9f4800b436 47893 remade
        results.json: 24c624b8fc7b803e 8439 git
        table.md: d9d3d8adf1b16375 282 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --algo ippo --seed 1) --run-dir runs/abl-ippo-s1 && matsmi evaluate --policy runs/abl-ippo-s1 --target-speed 1 --episodes 1000 --seed 0 --out
        docs/results/mappo-ablations/ippo-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/ippo-s1
      files:
        detection_curves.json: d53269e16b37f743 11228 remade
        detection_curves.png: b2e33596d4e1197a 49623 remade
        episodes.csv: 75867a7858cae122 50885 remade
        results.json: 727c97ef99c6f94e 8606 git
        table.md: 7fc0b923e4829b17 285 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --algo ippo --seed 2) --run-dir runs/abl-ippo-s2 && matsmi evaluate --policy runs/abl-ippo-s2 --target-speed 1 --episodes 1000 --seed 0 --out
        docs/results/mappo-ablations/ippo-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/ippo-s2
      files:
        detection_curves.json: 28882e62a41c0a9d 11243 remade
        detection_curves.png: c28a746627e45a8b 50824 remade
        episodes.csv: 16a1227a9cd2acd7 51122 remade
        results.json: fb99e478789df350 8631 git
        table.md: c0d12a4754114794 285 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --num-envs 256) --run-dir runs/abl-envs-256 && matsmi evaluate --policy runs/abl-envs-256 --target-speed 1 --episodes 1000 --seed 0 --out
        docs/results/mappo-ablations/envs-256
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/envs-256
      files:
        episodes.csv: 60f0075fea54afeb 53074 remade
        results.json: 83e6fa4bcc0c83d1 8426 git
        table.md: 7d42b02a37a0b33a 287 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --set observe_belief=true) --run-dir runs/abl-belief-obs && matsmi evaluate --policy runs/abl-belief-obs --target-speed 1 --episodes 1000
        --seed 0 --out docs/results/mappo-ablations/belief-obs
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/belief-obs
      files:
        detection_curves.json: 224afd851358fecc 11256 remade
        detection_curves.png: afc7365648d24a92 51366 remade
        episodes.csv: 57e6e4b32da0c9ae 55057 remade
        results.json: 87c56eca42909549 8645 git
        table.md: 8ad1c5a565b97f75 289 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --episodes 300000 --train-set init_action_std=0.3) --run-dir runs/abl-long-finetune-std0.3 && matsmi evaluate --policy runs/abl-long-finetune-std0.3
        --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/long-finetune-std0.3
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: mappo-ablations/long-finetune-std0.3
      files:
        detection_curves.json: 377b86029fe187fa 11249 remade
        detection_curves.png: 81af02dadbeef3e7 50844 remade
        episodes.csv: b20b4f80775758a7 53975 remade
        results.json: 6e2d53d2f930e958 8627 git
        table.md: aea17151799db48a 288 git
    - command: python -m studies.learning_curves runs/mappo-warm-1-s0 runs/abl-no-warm runs/matsmi-1 runs/maddpg-1 --labels "MAPPO, warm start from optimized" "MAPPO, no warm start" "MATSMI (paper recipe)"
        "MADDPG (paper recipe)" --out docs/results/learning_curves_1mps.png
      regenerated: false
      why_not: needs four training runs (runs/...), and wall-clock times of this machine
      files:
        learning_curves_1mps.png: 5d979381686f933a 99967 git
  paper-table1:
    regenerated_at:
      commit: abac8e9
      date: '2026-12-21'
      command: python -m studies.regenerate paper-table1 --update --train
    steps:
    - command: matsmi reproduce --preset paper --out runs/paper --workers 2 && cp -r runs/paper/table1.md runs/paper/results.csv runs/paper/grid.yaml runs/paper/timings.csv runs/paper/figures docs/results/paper/
      under: paper
      files:
        figures/detection-1mps.png: 40bca75a14b6bf29 76397 remade
        figures/detection-2mps.png: 3cb1a09094a6738a 67005 remade
        figures/detection-3mps.png: 5e821023f7920969 64278 remade
        figures/learning-1mps/fig3_learning_curves.png: 2d5720e1544bcac3 177004 remade
        figures/learning-1mps/fig4_matsmi_vs_maddpg.png: fb9e7f8156433392 126088 git
        figures/learning-2mps/fig3_learning_curves.png: 2e866650953e6fac 188675 remade
        figures/learning-2mps/fig4_matsmi_vs_maddpg.png: 91cf09f46371572b 134334 remade
        figures/learning-3mps/fig3_learning_curves.png: 859cffd211d16fa3 181059 remade
        figures/learning-3mps/fig4_matsmi_vs_maddpg.png: a5ee1c74b36e6858 131496 remade
        figures/paths-1mps-bayes.png: c801cf371e3e2a7c 38404 remade
        figures/paths-1mps-maddpg.png: 8cd5dbac4aef6561 79752 remade
        figures/paths-1mps-matsmi.png: 559c4122addae5a6 90333 git
        figures/paths-1mps-optimized.png: d8feb6f2c668cf35 34183 remade
        figures/paths-1mps-random.png: 46473990cbbbf272 186259 remade
        figures/paths-1mps-spiral.png: 691c800085c1dd20 48811 remade
        figures/paths-1mps-sweep.png: 06b6251f0908d8f1 39926 remade
        figures/paths-2mps-bayes.png: ee36b85aab29f2ec 51722 remade
        figures/paths-2mps-maddpg.png: 4089f31d600299fc 45137 remade
        figures/paths-2mps-matsmi.png: 472489edb492931d 44368 remade
        figures/paths-2mps-optimized.png: 2f10ac11fb5b5bd9 37100 remade
        figures/paths-2mps-random.png: afcbbbed59fceb0a 53603 remade
        figures/paths-2mps-spiral.png: 2e9df479d9ac1545 35741 remade
        figures/paths-2mps-sweep.png: b0fbda73c88e2583 37414 remade
        figures/paths-3mps-bayes.png: aca8a3401a03e663 42458 remade
        figures/paths-3mps-maddpg.png: 4571abac0e8dbc10 59802 remade
        figures/paths-3mps-matsmi.png: 79a20c299340885a 46469 remade
        figures/paths-3mps-optimized.png: ec8ea2816ebe2efc 35094 remade
        figures/paths-3mps-random.png: 985d175366e6d018 46895 remade
        figures/paths-3mps-spiral.png: fd6ed232d9b4428d 35555 remade
        figures/paths-3mps-sweep.png: 9f6e2f1e69f61182 33056 remade
        grid.yaml: e8130abdf93cb3f1 358 git
        results.csv: 2965c822928f8efe 15393 git
        table1.md: 346cad1676682db7 6660 git
        timings.csv: 06baeb0038b19761 829 git
  planners:
    regenerated_at:
      commit: 735ecf0
      date: '2026-12-20'
      command: python -m studies.regenerate planners --update
    steps:
    - command: matsmi evaluate --policy all --target-speed 1 --episodes 1000 --seed 0 --out docs/results/plans-1mps
      under: plans-1mps
      files:
        detection_curves.json: a0e0b3ae8e9afbe1 41406 remade
        detection_curves.png: 37b0668e0e29a6ec 90476 git
        episodes.csv: 2a24b1f53b0396c2 519358 remade
        results.json: ecf578479c7fc4a4 82505 remade
        table.md: 193dca3ae30eaab3 1272 git
    - command: matsmi evaluate --policy all --target-speed 2 --episodes 1000 --seed 0 --out docs/results/plans-2mps
      under: plans-2mps
      files:
        detection_curves.json: ddb05b8521a7f732 41813 remade
        detection_curves.png: c64ef54590af04eb 77721 git
        episodes.csv: 60654ee3296f885b 528584 remade
        results.json: 37467abe410123a5 82923 remade
        table.md: 8bb38910e79ae37f 1273 git
    - command: matsmi evaluate --policy all --target-speed 3 --episodes 1000 --seed 0 --out docs/results/plans-3mps
      under: plans-3mps
      files:
        detection_curves.json: 6d98c63aa4dc680b 41218 remade
        detection_curves.png: d0d0fd7fa1d85dda 73963 git
        episodes.csv: ce5ebac05e4d77ef 533131 remade
        results.json: 55035a0f37138377 82325 remade
        table.md: f108a9fcb335ccbe 1274 git
  plans:
    regenerated_at:
      commit: c3706ab
      date: '2026-12-21'
      command: python -m studies.regenerate plans --update
    steps:
    - command: matsmi plan --target-speed 1 --out docs/results/plans/plan-1mps.json
      under: plans
      files:
        plan-1mps.json: 83ea4d8756ad1bc2 15419 git
    - command: matsmi plan --target-speed 2 --out docs/results/plans/plan-2mps.json
      under: plans
      files:
        plan-2mps.json: 0b89697a5f18394f 14965 git
    - command: matsmi plan --target-speed 3 --out docs/results/plans/plan-3mps.json
      under: plans
      files:
        plan-3mps.json: 4dbe7b5a07ff3d59 13940 git
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/plans/plan-file-1mps.json
      under: plans
      files:
        plan-file-1mps.json: 7aa3cfed100dc8cc 6998 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/plans/plan-file-2mps.json
      under: plans
      files:
        plan-file-2mps.json: 128de88c15e15948 6987 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/plans/plan-file-3mps.json
      under: plans
      files:
        plan-file-3mps.json: 86be25cf6e2fd84a 6666 remade
    - command: matsmi evaluate --policy spiral --target-speed 1 --episodes 20000 --seed 0 --out docs/results/plans20k-1mps-spiral
      under: plans20k-1mps-spiral
      files:
        detection_curves.json: f3c87c9619733a2d 11810 remade
        detection_curves.png: 4d2dc0f6297bfdfb 50150 remade
        episodes.csv: 903bb4233102637e 809227 remade
        results.json: 620a0a5b296e2e42 9164 remade
        table.md: a09abdc3654427c4 300 git
    - command: matsmi evaluate --policy optimized --target-speed 1 --episodes 20000 --seed 0 --out docs/results/plans20k-1mps-optimized
      under: plans20k-1mps-optimized
      files:
        detection_curves.json: 6e8e3a60ebece86f 11844 remade
        detection_curves.png: 7eb8f10ed7be7f79 50775 remade
        episodes.csv: 8d1a0f78b84cfdf0 866819 remade
        results.json: cbdd22d6ed745a75 9207 remade
        table.md: f47f8019090c73fd 277 git
    - command: matsmi evaluate --policy spiral --target-speed 2 --episodes 20000 --seed 0 --out docs/results/plans20k-2mps-spiral
      under: plans20k-2mps-spiral
      files:
        detection_curves.json: 94f82e223fb2a790 11758 remade
        detection_curves.png: 77ce0ed6a2313339 49042 remade
        episodes.csv: bca293ee9e3f53e2 828511 remade
        results.json: ccccf3eee29a065c 9113 remade
        table.md: c90f5a680fa5b20f 300 git
    - command: matsmi evaluate --policy optimized --target-speed 2 --episodes 20000 --seed 0 --out docs/results/plans20k-2mps-optimized
      under: plans20k-2mps-optimized
      files:
        detection_curves.json: eb1576a8b2f994c2 11914 remade
        detection_curves.png: 1bb2ea7c95867d05 48913 remade
        episodes.csv: 36b5735a9be7f5f7 886390 remade
        results.json: 8cea3c0d9884d918 9299 remade
        table.md: 2bd69f261d3f03dc 277 git
    - command: matsmi evaluate --policy spiral --target-speed 3 --episodes 20000 --seed 0 --out docs/results/plans20k-3mps-spiral
      under: plans20k-3mps-spiral
      files:
        detection_curves.json: 308a99cd36ec3eca 11753 remade
        detection_curves.png: b062a892afe94dd5 48310 remade
        episodes.csv: 163d6035d7769ee8 838128 remade
        results.json: 9cbce82375c7d378 9121 remade
        table.md: 2d7120e1a90bc08f 300 git
    - command: matsmi evaluate --policy optimized --target-speed 3 --episodes 20000 --seed 0 --out docs/results/plans20k-3mps-optimized
      under: plans20k-3mps-optimized
      files:
        detection_curves.json: 32e7edb2cd64988d 11955 remade
        detection_curves.png: a493afaed557a9d4 48270 remade
        episodes.csv: ef495561a29c4a89 895568 remade
        results.json: 421ec6dea582075d 9315 remade
        table.md: 169ad9aee5c35fec 277 git
    - command: python -m studies.plan_results figures docs/results/plans/plan-1mps.json docs/results/plans/plan-2mps.json docs/results/plans/plan-3mps.json --evals docs/results/plans-1mps docs/results/plans-2mps
        docs/results/plans-3mps --out docs/results/plans
      under: plans
      files:
        plan_pod_curves.png: 0cb61ecf23d05f3e 23309 git
        plan_routes.png: 3258a6c7a8e2d703 35077 git
  transfer:
    regenerated_at:
      commit: ff725c9
      date: '2026-12-20'
      command: python -m studies.regenerate transfer --update
    steps:
    - command: matsmi plan --target-speed 1 --set drift=synthetic --out docs/results/plans/plan-synthetic-1mps.json
      under: plans
      files:
        plan-synthetic-1mps.json: d28933e89baa9706 14840 git
    - command: matsmi plan --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --out docs/results/plans/plan-field-1mps.json
      under: plans
      files:
        plan-field-1mps.json: d43fb556eae8cf2f 147395 remade
    - command: python -m studies.advected_tracks src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --out docs/results/plans/advected-maracoos.csv
      under: plans
      files:
        advected-maracoos.csv: 8e128000cd8d79ef 8538765 remade
    - command: matsmi plan --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --out docs/results/plans/plan-advected-1mps.json
      under: plans
      files:
        plan-advected-1mps.json: f4f7efdc55ae9b5b 13436 git
    - command: matsmi evaluate --policy spiral --target-speed 1 --set drift=synthetic --episodes 1000 --seed 0 --json docs/results/plans/transfer-synthetic-spiral.json
      under: plans
      files:
        transfer-synthetic-spiral.json: b4d8f8b9db807f80 6628 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --set drift=synthetic --episodes 1000 --seed 0 --json docs/results/plans/transfer-synthetic-plan-1mps.json
      under: plans
      files:
        transfer-synthetic-plan-1mps.json: 4f16dc77a5ebb990 6990 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-synthetic-1mps.json --target-speed 1 --set drift=synthetic --episodes 1000 --seed 0 --json docs/results/plans/transfer-synthetic-plan-synthetic-1mps.json
      under: plans
      files:
        transfer-synthetic-plan-synthetic-1mps.json: a098a13a594dfe29 6982 remade
    - command: matsmi evaluate --policy spiral --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --episodes 1000 --seed 0 --json docs/results/plans/transfer-field-spiral.json
      under: plans
      files:
        transfer-field-spiral.json: 1f4f68eec8e9eedd 6855 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --episodes 1000
        --seed 0 --json docs/results/plans/transfer-field-plan-1mps.json
      under: plans
      files:
        transfer-field-plan-1mps.json: 2ad95b5b0cb3031d 6980 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-field-1mps.json --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --episodes
        1000 --seed 0 --json docs/results/plans/transfer-field-plan-field-1mps.json
      under: plans
      files:
        transfer-field-plan-field-1mps.json: af1bccc6bc6cbdfe 7013 remade
    - command: matsmi evaluate --policy spiral --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --episodes 1000 --seed 0 --json docs/results/plans/transfer-advected-spiral.json
      under: plans
      files:
        transfer-advected-spiral.json: 6bf260cb83d37b3c 6838 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --episodes 1000 --seed 0 --json docs/results/plans/transfer-advected-plan-1mps.json
      under: plans
      files:
        transfer-advected-plan-1mps.json: 3290b64a15075949 6797 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-advected-1mps.json --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --episodes 1000 --seed 0 --json docs/results/plans/transfer-advected-plan-advected-1mps.json
      under: plans
      files:
        transfer-advected-plan-advected-1mps.json: b0709db0dde985d0 7045 remade
  varying:
    regenerated_at:
      commit: c3706ab
      date: '2026-12-21'
      command: python -m studies.regenerate varying --update
    steps:
    - command: matsmi plan --scenario varying --out docs/results/varying/plan-mixture.json
      under: varying
      files:
        plan-mixture.json: 53364c396c40cc71 14840 git
    - command: matsmi evaluate --policy all --scenario varying --episodes 1000 --seed 0 --out docs/results/varying/all-1000
      under: varying/all-1000
      files:
        detection_curves.json: b9511248e4e2b300 36073 remade
        detection_curves.png: 3148c0a9a1b1bd4d 78344 remade
        episodes.csv: e9567e5bdc62d255 427532 remade
        results.json: ddcf0b4e6bb04ec7 69780 remade
        table.md: c50a6c3062e204a4 1102 git
    - command: matsmi evaluate --policy spiral --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-spiral
      under: varying/e10k-spiral
      files:
        detection_curves.json: 8c7c4bee0b976b0e 11621 remade
        detection_curves.png: 7354b47ab857b10b 50300 remade
        episodes.csv: 88a2dcca252d681d 407183 remade
        results.json: f9dbb5f31a23928a 9067 remade
        table.md: 7ffafcdf3ba71474 278 git
    - command: matsmi evaluate --policy optimized --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-optimized
      under: varying/e10k-optimized
      files:
        detection_curves.json: b5abe5af82d72e36 11626 remade
        detection_curves.png: 9ec9d50c3487d38a 50768 remade
        episodes.csv: ec787e0278c7038f 436253 remade
        results.json: 2abaf06dbe461d5c 9094 remade
        table.md: a991e64e02c863f4 281 git
    - command: matsmi evaluate --policy optimized-per-speed --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-optimized-per-speed
      under: varying/e10k-optimized-per-speed
      files:
        detection_curves.json: c7dd1f6744187a10 11636 remade
        detection_curves.png: 49f14a8bf1bb3149 51367 remade
        episodes.csv: 36e2ed38f137bbbe 536156 remade
        results.json: 44a566bbd3a5d55c 9114 remade
        table.md: 1f7547c84722e898 291 git
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-plan-2mps
      under: varying/e10k-plan-2mps
      files:
        detection_curves.json: fbb133870ce46c04 11636 remade
        detection_curves.png: 6b33666904f0b73b 50792 remade
        episodes.csv: fc3ebe394ebf946f 536337 remade
        results.json: 6efeb90eb6117a39 9266 remade
        table.md: cf3cf452b8d71966 291 git
    - command: matsmi evaluate --policy spiral --scenario varying --set start_spread_m=0 --episodes 10000 --seed 0 --out docs/results/varying/e10k-no-spread-spiral
      under: varying/e10k-no-spread-spiral
      files:
        detection_curves.json: 9e81909afd4a735a 11629 remade
        detection_curves.png: 84352bca46875d23 50298 remade
        episodes.csv: f7f2c92affeec44b 407312 remade
        results.json: 551728c853341f4a 9083 remade
        table.md: a4618702fdee2af8 278 git
    - command: matsmi evaluate --policy optimized --scenario varying --set start_spread_m=0 --episodes 10000 --seed 0 --out docs/results/varying/e10k-no-spread-optimized
      under: varying/e10k-no-spread-optimized
      files:
        detection_curves.json: 82e940adcd1b5c6c 11630 remade
        detection_curves.png: 4d058d9aa1b797ca 50566 remade
        episodes.csv: a7923ca36862ce68 436587 remade
        results.json: 47c903c7627f0cab 9092 remade
        table.md: 652fdbb9a0ac0a30 281 git
    - command: matsmi evaluate --policy optimized-per-speed --scenario varying --set start_spread_m=0 --episodes 10000 --seed 0 --out docs/results/varying/e10k-no-spread-optimized-per-speed
      under: varying/e10k-no-spread-optimized-per-speed
      files:
        detection_curves.json: 47bd5d43a883fef8 11624 remade
        detection_curves.png: 69e5749aec4c54bf 51335 remade
        episodes.csv: 9e11726df291b0d9 536246 remade
        results.json: d5947fe15ee2463e 9088 remade
        table.md: 84b38092b28bcde5 291 git
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-1-1.json
      under: varying/cross
      files:
        cross-1-1.json: 2690dc644b9a1af8 7000 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-1-2.json
      under: varying/cross
      files:
        cross-1-2.json: a86667a8c033a108 6809 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-1-3.json
      under: varying/cross
      files:
        cross-1-3.json: 501d953791c3b473 6790 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-2-1.json
      under: varying/cross
      files:
        cross-2-1.json: f4b65ce15fd5dab6 6988 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-2-2.json
      under: varying/cross
      files:
        cross-2-2.json: 6d8c4ff72b8581c7 6989 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-2-3.json
      under: varying/cross
      files:
        cross-2-3.json: bb3c62f94345f4d6 6961 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-3-1.json
      under: varying/cross
      files:
        cross-3-1.json: 570b2db603a920ac 6972 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-3-2.json
      under: varying/cross
      files:
        cross-3-2.json: 7a79b7ae18e69781 6976 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-3-3.json
      under: varying/cross
      files:
        cross-3-3.json: 0e85adf3009c987d 6668 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 3 --episodes 10000 --seed 0 --json docs/results/varying/cross/e10k-at-3-plan-1.json
      under: varying/cross
      files:
        e10k-at-3-plan-1.json: 448ff9d4b716e0fe 7399 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 3 --episodes 10000 --seed 0 --json docs/results/varying/cross/e10k-at-3-plan-3.json
      under: varying/cross
      files:
        e10k-at-3-plan-3.json: 911a834c9b14422b 7407 remade
    - command: matsmi train --algo mappo --scenario varying --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-varying-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-varying-s0 --scenario varying
        --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: varying/e10k-mappo-varying-s0
      files:
        detection_curves.json: 011f69103977f5b0 11613 remade
        detection_curves.png: fd3dceb5e08847c9 51569 remade
        episodes.csv: 295d645a265237a2 586396 remade
        results.json: 243784e2a4d8a3c3 9102 git
        table.md: 0a5cd220b279f14f 296 git
    - command: matsmi train --algo mappo --scenario varying --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-varying-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-varying-s1 --scenario varying
        --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-s1
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: varying/e10k-mappo-varying-s1
      files:
        detection_curves.json: 6084951527de73aa 11646 remade
        detection_curves.png: 1bad8caef78097f7 51556 remade
        episodes.csv: c5390743aedfdc34 586677 remade
        results.json: a894d1c0c88b8f43 9151 git
        table.md: 55d66d7b994a1038 296 git
    - command: matsmi train --algo mappo --scenario varying --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-varying-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-varying-s2 --scenario varying
        --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-s2
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: varying/e10k-mappo-varying-s2
      files:
        detection_curves.json: 456ea42c0b3711f3 11656 remade
        detection_curves.png: f9a973bdd623559c 51620 remade
        episodes.csv: e696f8ca0b8fe7fd 586582 remade
        results.json: d688df407f932282 9164 git
        table.md: 39762793c6e659c1 296 git
    - command: matsmi train ... --train-set warm_rounds=6 --train-set warm_epochs=20 --seed 0 --run-dir runs/mappo-varying-long-clone-s0 (the recipe above, one change) && matsmi evaluate --policy runs/mappo-varying-long-clone-s0
        --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-long-clone-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: varying/e10k-mappo-varying-long-clone-s0
      files:
        detection_curves.json: dc84b55e180d1a73 11655 remade
        detection_curves.png: b5d3a07a2a8d5702 52268 remade
        episodes.csv: da628b9408cd3051 696523 remade
        results.json: 37f77b04b8e16669 9159 git
        table.md: 850ccbeaabfc9eaf 307 git
    - command: matsmi train ... --set observe_start=true --train-set warm_epochs=10 --seed 0 --run-dir runs/mappo-varying-start-s0 (the recipe above, one change) && matsmi evaluate --policy runs/mappo-varying-start-s0
        --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-start-s0
      regenerated: false
      why_not: needs matsmi train runs (minutes to an hour each)
      under: varying/e10k-mappo-varying-start-s0
      files:
        detection_curves.json: 34b7759152058332 11643 remade
        detection_curves.png: f1771b4a1d8c4419 51976 remade
        episodes.csv: 09af978f97798829 646777 remade
        results.json: a1e59059894667db 9144 git
        table.md: 860e6375dd9635fa 302 git
