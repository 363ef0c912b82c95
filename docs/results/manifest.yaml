format: matsmi-results-manifest/2
studies:
  bayes-vs-spiral:
    regenerated_at:
      commit: 735ecf0
      date: '2026-12-20'
      command: python -m studies.regenerate bayes-vs-spiral --update
    steps:
    - command: python -m studies.bayes_vs_spiral --episodes 500 --out docs/results/bayes-vs-spiral/bayes_vs_spiral.json
      files:
        docs/results/bayes-vs-spiral/bayes_vs_spiral.json: 9b313ee9fe6c6b921f508836adbf148a0f8ef0c353371bddab4fe28dc5b4a81f 1639 git
  calibration:
    regenerated_at:
      commit: 4a669dc
      date: '2026-12-20'
      command: python -m studies.regenerate calibration --update
    steps:
    - command: python -m studies.calibrate_spiral --episodes 1000 --out docs/results/calibration/calibration.json
      files:
        docs/results/calibration/calibration.json: d5c531417743dccfff8def00e8e47f70634a4a6238d1e0037f5d60d2c70c2384 5678 git
  cases:
    regenerated_at:
      commit: b2bbb90
      date: '2026-12-21'
      command: python -m studies.regenerate cases --update
    steps:
    - command: matsmi evaluate --policy all --case piw-new-jersey --episodes 1000 --seed 0 --out docs/results/cases/piw-new-jersey
      files:
        docs/results/cases/piw-new-jersey/detection_curves.json: e6baf22e62e3d47abac8c7b34a60b6c215cc016b19a88128daf3be74c9262229 7349 remade
        docs/results/cases/piw-new-jersey/detection_curves.png: bf19c174be5fad4f0d4393810ed86e20dbe3a3834bce3d2d588df096a17abdab 77890 remade
        docs/results/cases/piw-new-jersey/episodes.csv: b8b671065283503a9866c49ce8c95e62b79b5b744e26a6df546103bd76c292c3 347875 remade
        docs/results/cases/piw-new-jersey/results.json: 590121d8c00fc6998941fc3a2a6f0c9ff3752c2fa7d679c39902b5e5f273fbd2 19728 remade
        docs/results/cases/piw-new-jersey/table.md: 86cb82bb0d014d68b0c448597799111848ed0a1db3774a091bf2e8cd6197aaf6 893 git
    - command: python -m studies.case_results piw-new-jersey docs/results/cases/piw-new-jersey
      files:
        docs/results/cases/piw-new-jersey-summary.json: 8d50abcf16bbdbeb78f56b6996e83fd37f0055c39556c22b8c0313fe23769c97 2623 git
        docs/results/cases/piw-new-jersey-summary.md: cfcb6912980ad079361a5b6e84dae3005c8cd7d9ba0e9cf366c404165342ee8f 1379 git
        docs/results/cases/piw-new-jersey.png: d55495501c3e230fa156cc203acad24b0ed5f058ea9aacebf10294650a07abac 74658 git
    - command: matsmi evaluate --policy all --case liferaft-norway --episodes 1000 --seed 0 --out docs/results/cases/liferaft-norway
      files:
        docs/results/cases/liferaft-norway/detection_curves.json: cf292e93db7e9730a03b8865fbc784c1822ccd27925fdd25ecd540fd25c49137 7320 remade
        docs/results/cases/liferaft-norway/detection_curves.png: fa24d7b0f9639c2d7de577389f99add631dc4599206624c943d3445824e8da07 84361 remade
        docs/results/cases/liferaft-norway/episodes.csv: 2718394d0bf8155968f8e7d828fed3a0d68720e8fc7d9d5d0a2ade3134f48691 345049 remade
        docs/results/cases/liferaft-norway/results.json: a0b505743fcb19c335035eb7624bf157c4b1218cbb8779966267cd83cc2f6f55 19645 remade
        docs/results/cases/liferaft-norway/table.md: c4fc6f63a96c4b8814e8e872c86b96e0a796f9a627d2d538b09cc9d8c5dc889b 892 git
    - command: python -m studies.case_results liferaft-norway docs/results/cases/liferaft-norway
      files:
        docs/results/cases/liferaft-norway-summary.json: 1a4a87f1b980f2b876df8f44307ce9920a0209b79128dc71201983376f50a125 2556 git
        docs/results/cases/liferaft-norway-summary.md: f340284b3f73f6d2e49c89cee387184474e2e2f583bca8b3b7f4df7d5c4ffd7f 1381 git
        docs/results/cases/liferaft-norway.png: bdb3b75c6072ddab1df12e9409bb55a29528007817affcd61cc319f11e56c1ed 70875 git
  information-cases:
    regenerated_at:
      commit: 74bfe4d
      date: '2026-12-21'
      command: python -m studies.regenerate information-cases --update
    steps:
    - command: python -m studies.information --cases liferaft-norway piw-new-jersey --episodes 1000 --seed 7 --out docs/results/information/cases-pinger.json
      files:
        docs/results/information/cases-pinger.json: a3f5f416f423a3e07b03c77ab79ddaaf4c85e7d23d62a8e97f729385b654a89d 2736 git
  information-cases-currents:
    regenerated_at:
      commit: 8ec0707
      date: '2026-12-21'
      command: python -m studies.regenerate information-cases-currents --update
    steps:
    - command: python -m studies.information --cases liferaft-norway piw-new-jersey --case-world measured-currents --episodes 1000 --seed 7 --out docs/results/information/cases-currents.json
      files:
        docs/results/information/cases-currents.json: f9f0088cc9ece14abb7b2728ccedf966ae4c338e3906f241e4d530cd5d5a8f2f 6548 git
  information-currents:
    regenerated_at:
      commit: 44d1af9
      date: '2026-12-20'
      command: python -m studies.regenerate information-currents --update
    steps:
    - command: python -m studies.information --worlds measured-currents --episodes 1000 --seed 7 --out docs/results/information/measured-currents.json
      files:
        docs/results/information/measured-currents.json: 76ca7650f8a5fb9893e38df13e94faf617043114580fc8b461c79ac2823695a8 3183 git
  information-currents-ablations:
    regenerated_at:
      commit: e8772ab
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-ablations --update
    steps:
    - command: python -m studies.information --worlds measured-currents --speeds 2 --episodes 1000 --seed 7 --ablations --out docs/results/information/measured-currents-ablations.json
      files:
        docs/results/information/measured-currents-ablations.json: 4c67994f50127b97789b504ce0a73fc954608b6417ef16b29098921ba2fa7baa 4200 git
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
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-currents-heading-2mps-s0/detection_curves.json: dfa9ee1c06457fc11abaf5bd0b6a622b17ea221ce4b6c22bede94e17279fa1d3 11276 remade
        docs/results/information/mappo-currents-heading-2mps-s0/detection_curves.png: a3fcebfa05f19a752fcc2c6b1552237fb2c6c3b0383ef158f07b6326f1e356be 53020 remade
        docs/results/information/mappo-currents-heading-2mps-s0/episodes.csv: 75ae16db7b0d4901b801783317f271c0ec8580d1b3e74cabf64ee7d186595604 68179 remade
        docs/results/information/mappo-currents-heading-2mps-s0/results.json: fe74f44e73b156930fa6b6b6caad6a6193cc1ac2c9af805c5446a61dd8684744 8914 remade
        docs/results/information/mappo-currents-heading-2mps-s0/table.md: ff7272361decfd586a7bc7a4cbbae9a7e7d0bf7ef62d68ddb1051c4682f51b1d 302 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-currents-heading-2-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-2-s1 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-2mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-currents-heading-2mps-s1/detection_curves.json: c5cf47dd460bdfefc99b265b4a1f0c1bd6a7a785ab04be12055b6466ee91073d 11273 remade
        docs/results/information/mappo-currents-heading-2mps-s1/detection_curves.png: 064d0857ba7ac5c99ea3c864cdd19e8002b16678c96bc1d4ae80910adfa26ae9 52857 remade
        docs/results/information/mappo-currents-heading-2mps-s1/episodes.csv: d22d6091f9785e6d12e950699bd2ebb3c20633360bf1e11226938433fde99bcb 68216 remade
        docs/results/information/mappo-currents-heading-2mps-s1/results.json: 95ce3f0e2279c9df6916eb542108fdebc703f891522aa565afee3ebd4f414eda 8911 remade
        docs/results/information/mappo-currents-heading-2mps-s1/table.md: 745f20cf82dead63956fcc0991adc00d84c6b4303c49a47461c433590276e1ca 302 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-currents-heading-2-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-2-s2 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-2mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-currents-heading-2mps-s2/detection_curves.json: 594d97f75fcde56d8039c302d0c1413736ec135f17fbbdef9fbc26697cebc08c 11256 remade
        docs/results/information/mappo-currents-heading-2mps-s2/detection_curves.png: 363f239f9f1700d7f4bea5f84bd0c8f6166e9be90bbc6cf45c8d7302902e38ef 52123 remade
        docs/results/information/mappo-currents-heading-2mps-s2/episodes.csv: 9f7b2360cab232122588cd44f7d1a55921cb997b3253a75d7e4f5972db042629 68274 remade
        docs/results/information/mappo-currents-heading-2mps-s2/results.json: 32ee5961d48acf387e2254d01d351a454a5b6de1e8662e883b86c817948a3680 8903 remade
        docs/results/information/mappo-currents-heading-2mps-s2/table.md: 79fbfaf132e50b0bd3f8abbf312d0f670af3ac0b8de29eedab12aa069d8e9340 302 remade
  information-currents-learned:
    regenerated_at:
      commit: 7b181a4
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-learned --update
    steps:
    - command: matsmi evaluate --scenario measured-currents --target-speed 2 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/currents-2mps-optimized
      files:
        docs/results/information/currents-2mps-optimized/detection_curves.json: 226101f25a11442230d3c309c0d7ea6ad4d26cd0c4c4b3fa7c8e3fa4397a5451 11237 remade
        docs/results/information/currents-2mps-optimized/detection_curves.png: ad7e738070dc609c0ad696c9d1e012bb08712492351a29b94f91e07fdbd0a631 51583 remade
        docs/results/information/currents-2mps-optimized/episodes.csv: 4760343315b2580c2917e2f653f1d2bef021e8348104e7a7fb14bec9ffdf36cf 42541 remade
        docs/results/information/currents-2mps-optimized/results.json: 0f82fc51198711997840ecf651924d2c829039274ecdb2b15d2d42428461dcce 8728 remade
        docs/results/information/currents-2mps-optimized/table.md: 1b7e16119a64272cbd2e1876304a25b929b4ebe26e0d9455ec76822f295deb31 276 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 2 --policy replan --episodes 1000 --seed 7 --out docs/results/information/currents-2mps-replan
      files:
        docs/results/information/currents-2mps-replan/detection_curves.json: 3cada5093b72e42cc265d1d94888697517e50cb88c1335564d3592adbb88217f 11243 remade
        docs/results/information/currents-2mps-replan/detection_curves.png: e8f97f4c06d7d818ddb109f48cda3c6137372830044875340071b978aa279f27 50948 remade
        docs/results/information/currents-2mps-replan/episodes.csv: 9587a5c733944314130a7cbe5826f96b810386505ea557728f75fddbd56b8092 38864 remade
        docs/results/information/currents-2mps-replan/results.json: 292056c36d18eb69847a821cf835700100315468dda10ba0274a4ac2f47bfa4a 8742 remade
        docs/results/information/currents-2mps-replan/table.md: 197613c4f20e5a16225393d8e1d05cd42b289ed38c5763fbdfa3758debdc0029 273 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-moving-2-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-currents-moving-2-s0 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-2mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-currents-2mps-s0/detection_curves.json: 25083927a226a4fcd57e7dfdd2cca2c81f1c196be6f630c372a5681e6622ad0d 11262 remade
        docs/results/information/mappo-currents-2mps-s0/detection_curves.png: a11d23a73cd2d7370bb94fc36b4ef763c33cb46752c09a9481564274a0068078 53924 remade
        docs/results/information/mappo-currents-2mps-s0/episodes.csv: c87cf6074f450f6945d6226298640d459ba794f1e7e647e2e5ee6ab8cf36df12 67616 remade
        docs/results/information/mappo-currents-2mps-s0/results.json: 53bc71c65ef0d849784338ec61d74b53fb457e424ce568a083208a39cc50f345 8898 remade
        docs/results/information/mappo-currents-2mps-s0/table.md: b8f3a029bb57adc5f98ef3fb9ba781b2deb41cd5a644ce9230a33cd37cf5d407 301 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-currents-moving-2-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-currents-moving-2-s1 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-2mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-currents-2mps-s1/detection_curves.json: bc0418b8a80d3d7b3b4ff1854893419065a30617d3ab4676717cf9df5189faa5 11266 remade
        docs/results/information/mappo-currents-2mps-s1/detection_curves.png: 83009aabfea1e20d67948cf3531713b505c6de0b71378d7bd98cd17dab1d68b4 53875 remade
        docs/results/information/mappo-currents-2mps-s1/episodes.csv: 0bee056c1d298181dd44f6f55f5b5db99b59940745cf04122a2bb583b562ab99 67563 remade
        docs/results/information/mappo-currents-2mps-s1/results.json: 2c6524b6b22e080cc2db4fb9a2144a011a476342965fd905bd01390a863f0b5c 8903 remade
        docs/results/information/mappo-currents-2mps-s1/table.md: bb74aa5703951e751355b18e646e6436ba1528cf6a6bc1ad1de85127464a42f4 301 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-currents-moving-2-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-currents-moving-2-s2 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-2mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-currents-2mps-s2/detection_curves.json: 919deb0039eda221102bc8c1e2e6b36a06ce8598fb522a191d72a8e656a0a5c1 11255 remade
        docs/results/information/mappo-currents-2mps-s2/detection_curves.png: 4008443401f59847af9423363531f88d56678c7093c90a77776bf3b303c151f0 53836 remade
        docs/results/information/mappo-currents-2mps-s2/episodes.csv: e3129c29f4bbc9714c8018bf7505ffa69888c88bd155c6164588e53bef22d663 67566 remade
        docs/results/information/mappo-currents-2mps-s2/results.json: b2d490a1a2013a6e2bb75a2a94c1e73d950a38e9885e0a3288f3e13518f06673 8901 remade
        docs/results/information/mappo-currents-2mps-s2/table.md: 6cac3ae59ca91754fdfccbebe960591b3212613081e92e796a3b609a120ecd11 301 remade
  information-currents-speeds:
    regenerated_at:
      commit: 2d1ebf9
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-speeds --update
    steps:
    - command: matsmi evaluate --scenario measured-currents --target-speed 1 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/currents-1mps-optimized
      files:
        docs/results/information/currents-1mps-optimized/detection_curves.json: 36994cc34614593e7be47e34130be022870746c0e39a9efa12e32b0582bf4096 11215 remade
        docs/results/information/currents-1mps-optimized/detection_curves.png: 16399701b66eee47f621941f3781f05dafc043e82d35c107c212634a718c65cc 51861 remade
        docs/results/information/currents-1mps-optimized/episodes.csv: f122349b5d4fcf997fdf1ee63d70e399d8b361c7c3fc76920b74416566316532 41424 remade
        docs/results/information/currents-1mps-optimized/results.json: 21a23d43eda4afb14e2acd39eb24d20e2dbb17178904e15896ea626a832c7aed 8700 remade
        docs/results/information/currents-1mps-optimized/table.md: ce53bc972ce81b74b007994f4bc024fcecc0a25aecdb7a0d00fd45a9fdce4d3a 276 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 1 --policy replan --episodes 1000 --seed 7 --out docs/results/information/currents-1mps-replan
      files:
        docs/results/information/currents-1mps-replan/detection_curves.json: ab7c62f29cf0ed53cf28baca68380d5e2cbed310b024096a0a92f0c58b34ee4e 11247 remade
        docs/results/information/currents-1mps-replan/detection_curves.png: af5067f26811f6ba2d44cb1b9094a0da84209ed074c62cdd7e01d6cd4b898bc2 51495 remade
        docs/results/information/currents-1mps-replan/episodes.csv: bfece84283cbabbeceab8d846502135f5e30a81def78ab6fbfdec1978a41539f 38193 remade
        docs/results/information/currents-1mps-replan/results.json: bbe62b48e66ba909ea2e07a52785df3e0813033bf52b94d80d1a2b9ae2284f36 8758 remade
        docs/results/information/currents-1mps-replan/table.md: e883896f9b44450395b4dc8e5b1529f7677ab81982c141fc99add66d4ce99cb4 273 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-heading-1-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-1-s0 --scenario measured-currents --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-1mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-currents-heading-1mps-s0/detection_curves.json: 3a3c876344a990b1d36691b0aa8c6e8a575b3c900f96ce8cd6198222ac6bd895 11256 remade
        docs/results/information/mappo-currents-heading-1mps-s0/detection_curves.png: 83c14a7d775b43837ddbf4df214ee261ab31a715bbaea16409fbb852564f9ef6 53998 remade
        docs/results/information/mappo-currents-heading-1mps-s0/episodes.csv: 7707c6afdcd1c09c179784161227179c6b666108a0742da6edc35a0e6a2a0190 67540 remade
        docs/results/information/mappo-currents-heading-1mps-s0/results.json: f77f845cfad6b3695896f967bf418fdff42b4542ba530c8d4010b66efebde093 8880 remade
        docs/results/information/mappo-currents-heading-1mps-s0/table.md: 96a6d7bbefc5517d0ab4c511a8f7777fc770350112b1bcc3e4d76e82129f7b85 302 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 3 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/currents-3mps-optimized
      files:
        docs/results/information/currents-3mps-optimized/detection_curves.json: cb6becc60ed508ce710e0e201b582188ae0045aef6f95a04cb7e82453bcfdc0b 11246 remade
        docs/results/information/currents-3mps-optimized/detection_curves.png: adcd8eaec09540f8c55946c093d03a369f97d7a3cad40c9356407bdbfa02204e 50430 remade
        docs/results/information/currents-3mps-optimized/episodes.csv: 01917075cf7ddeea19e793add63c0b9ae721c3f41018d58525c15f349546753e 43005 remade
        docs/results/information/currents-3mps-optimized/results.json: d905ec6f54314d6733cf79f0ca775b1cfebf498e5bd25cc76bbbb1de9dbd5838 8725 remade
        docs/results/information/currents-3mps-optimized/table.md: 0bff4a247b9973e9e6136cc0803a598085f7782b1b67e8bb5550cfd101fdc534 276 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 3 --policy replan --episodes 1000 --seed 7 --out docs/results/information/currents-3mps-replan
      files:
        docs/results/information/currents-3mps-replan/detection_curves.json: 2ac2ee78c99efc9725861838ba0f2bdd58c85fe51e6888850f833366d070fdc5 11235 remade
        docs/results/information/currents-3mps-replan/detection_curves.png: c9f110ee43dfb888abe47bda3ffa5e13392078ea2f7e01142d935cf12815aba7 50888 remade
        docs/results/information/currents-3mps-replan/episodes.csv: 560bd6d7f14ddf47530a56e08ec78fc0dda0f70a97164dfa2d6a272c2177efee 39397 remade
        docs/results/information/currents-3mps-replan/results.json: bf48c42f02e939623796a7eefb552886cc07a32446d739ffc9ef1c65efe57461 8731 remade
        docs/results/information/currents-3mps-replan/table.md: d01fa25d3b064375368fc61b9853f4791dce2305fe54c5c9839e38af5bcf29f1 273 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-heading-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-3-s0 --scenario measured-currents --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-3mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-currents-heading-3mps-s0/detection_curves.json: f9e071cafa1209b3681a3a0c63ff88e929ce7eeb1cf4b8716a1db42c83b3a064 11272 remade
        docs/results/information/mappo-currents-heading-3mps-s0/detection_curves.png: c6d890dbd09c716482a3c388552cf68a2e313508fef1e282577131ee819ba864 52124 remade
        docs/results/information/mappo-currents-heading-3mps-s0/episodes.csv: 942b1c7942af1a3172418da8643dcdd735285422702a0e1ac96602e0eea86449 68686 remade
        docs/results/information/mappo-currents-heading-3mps-s0/results.json: c293aa25d58e3a1d1da06e34cd119b1daadb109e64547425c7aca91fdebe0bef 8902 remade
        docs/results/information/mappo-currents-heading-3mps-s0/table.md: 8a44b0a9b5482da5dad3b1cc65538d3ff81900c149d1dc6d5aabdbeb23ea994d 302 remade
  information-learned:
    regenerated_at:
      commit: 279d769
      date: '2026-12-21'
      command: python -m studies.regenerate information-learned --update
    steps:
    - command: matsmi evaluate --scenario pinger --target-speed 1 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/pinger-1mps-optimized
      files:
        docs/results/information/pinger-1mps-optimized/detection_curves.json: ede6def29a3585645aef7364d76c23a8dcfff61d22590ae0957fd702585c7606 11226 remade
        docs/results/information/pinger-1mps-optimized/detection_curves.png: f21eb18180ae8084cfaaa937bbb7244eb8865dfa24b0f1b66ca8f257285cc7ba 50202 remade
        docs/results/information/pinger-1mps-optimized/episodes.csv: 0813f1e1e662616a4068608a1ddc5f4e051514167fa07af16afb8ee25fb8b69d 41888 remade
        docs/results/information/pinger-1mps-optimized/results.json: c7af9e7901340087cb4e48566f7fcce9aba64f13360e3d5f02725d0eb1c9db1e 8657 remade
        docs/results/information/pinger-1mps-optimized/table.md: cb985a443b891dc4b25062af777956191c4962e822671473c5aafd9a94eb4f33 276 remade
    - command: matsmi evaluate --scenario pinger --target-speed 1 --policy replan --episodes 1000 --seed 7 --out docs/results/information/pinger-1mps-replan
      files:
        docs/results/information/pinger-1mps-replan/detection_curves.json: 270ce1dba4584ada5ae6a7c5aa09956618c61aadb4ac00b2e726b574be933439 11244 remade
        docs/results/information/pinger-1mps-replan/detection_curves.png: 551d3ebcb1a0998e5d3f230461ee064761965750d53283a84cb6c41c0706e2e5 50651 remade
        docs/results/information/pinger-1mps-replan/episodes.csv: c0f92f7b66c156eb23d81b0075a6edea490781e6cc994606d3190b9038d2bbb5 37300 remade
        docs/results/information/pinger-1mps-replan/results.json: 8e75f4129c1ca69b722e3114c6da6e09ed5cc1993990a7d425cc028d03647926 8689 remade
        docs/results/information/pinger-1mps-replan/table.md: 3bba825473e9c411b20f54767dd03ef1c14a9845672a13bbc24fe0b9c0251da8 270 remade
    - command: matsmi evaluate --scenario pinger --target-speed 3 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/pinger-3mps-optimized
      files:
        docs/results/information/pinger-3mps-optimized/detection_curves.json: 16e383ac57aca007abca7665394f2372f393a60c5f423069f4ee4960c3b7d89a 11248 remade
        docs/results/information/pinger-3mps-optimized/detection_curves.png: c6e0255973c623dce7993455b2a64286a5712674c395a2db9b8cd3531fc6cf7d 49213 remade
        docs/results/information/pinger-3mps-optimized/episodes.csv: b79d4deda0df035e40cb7333738cfd14560c82f7fb857fe04c8d166214e1b735 43380 remade
        docs/results/information/pinger-3mps-optimized/results.json: 1404299c1f9229a1c2839dcf715f19c9f3f67888fa1b3a8e737c84818e88d86d 8681 remade
        docs/results/information/pinger-3mps-optimized/table.md: 2b28bac676d9bde90391fc546dd2065439c0ee391ee67b4932b099e139e09c78 276 remade
    - command: matsmi evaluate --scenario pinger --target-speed 3 --policy replan --episodes 1000 --seed 7 --out docs/results/information/pinger-3mps-replan
      files:
        docs/results/information/pinger-3mps-replan/detection_curves.json: 64d03d8b41a00be8dd2e272a1d5170c94766a4d5d6963a26f30b2f741d2f87eb 11246 remade
        docs/results/information/pinger-3mps-replan/detection_curves.png: 915ff12496ff70ea7bc31b10ed6a08db0d355f7e22d6bf52ea45ff7f71ba3198 49562 remade
        docs/results/information/pinger-3mps-replan/episodes.csv: c7d1a0eb270dda57e6ce25101bd616fc068a6c3f752beea0edea78437cd521c3 38638 remade
        docs/results/information/pinger-3mps-replan/results.json: 9adc2b432da6228e18bd41e54f264eca36a9b21c4ab673c179d0329a2c494a6b 8690 remade
        docs/results/information/pinger-3mps-replan/table.md: 502da3b97507ddd04b259af0083452d035fd57c2790fa11e9f8d15ae527268d0 273 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-replan-1-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-1-s0 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-1mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-replan-1mps-s0/detection_curves.json: 45e439ae87af3934c328a367ad4daf81b843416e66974a745509ce5d8b8d5a2e 11270 remade
        docs/results/information/mappo-pinger-replan-1mps-s0/detection_curves.png: ce3dd68387bee6ec745f6c1c4aa0a999b51205742f57f443f61b3bb550d3d4e0 52635 remade
        docs/results/information/mappo-pinger-replan-1mps-s0/episodes.csv: 7ec2c4b5f0b0bee36c4af8952d772772731c6ddf453e8f70584877d3208fa126 63410 remade
        docs/results/information/mappo-pinger-replan-1mps-s0/results.json: e6191d186e2368070c829075195ae459603a493a2cb86652667a2065079196d9 8832 remade
        docs/results/information/mappo-pinger-replan-1mps-s0/table.md: e0e8654966f25598353b6bcf774ed8243be69fe6622336fb22dad4fad6cec95c 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-replan-1-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-1-s1 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-1mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-replan-1mps-s1/detection_curves.json: eaee2007ef37c6bd69f62f7ed738363e80dfd634c239b9d07ca6d52414ae73cc 11273 remade
        docs/results/information/mappo-pinger-replan-1mps-s1/detection_curves.png: e1b95b863e76908ea5ec9ee7cd2344cca6aaf046a40e961fcab36198be2433e8 52207 remade
        docs/results/information/mappo-pinger-replan-1mps-s1/episodes.csv: 396de602688320a57d1215ac7667df5215c77134fe695a03dc998862feb1574c 63346 remade
        docs/results/information/mappo-pinger-replan-1mps-s1/results.json: c4415c52769ee4f5556fc3690829e2e3ac2474b14fb6e269c060086c062f677c 8838 remade
        docs/results/information/mappo-pinger-replan-1mps-s1/table.md: a9b29d63cc7f0a67f2f187287bc38585e5657bbb38d2fd2e3c705a5d8814759a 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-replan-1-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-1-s2 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-1mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-replan-1mps-s2/detection_curves.json: eb084ae9eaf907243bbc2509ead02e6b5d390e77e44ece93e385a1a07685ed03 11266 remade
        docs/results/information/mappo-pinger-replan-1mps-s2/detection_curves.png: 1d7c139cd50926e85b59030e3ad7b2b775c33b3d6181558307d1c1102b59cd50 52697 remade
        docs/results/information/mappo-pinger-replan-1mps-s2/episodes.csv: ecf81c8c73732bc91f3e551b1ab4e71ed7afa79233ea37260bb3e9ac3417c117 63306 remade
        docs/results/information/mappo-pinger-replan-1mps-s2/results.json: 58a23b8df855cd75f2e41e8e8997acb2f8c90fa5b65497dfafd1719873fa83cc 8832 remade
        docs/results/information/mappo-pinger-replan-1mps-s2/table.md: 77fccf84205203b48be3cc99c5ac239224c084ecf55124d9c2cdabacaf6b2b5e 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-replan-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-3-s0 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-3mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-replan-3mps-s0/detection_curves.json: e93a248d5c18cef2fbda7f5f8252aedf704a1dfb19331493026785bd05c32cef 11275 remade
        docs/results/information/mappo-pinger-replan-3mps-s0/detection_curves.png: 4ae10d4e827b9c63320bbd248a5acab559a7dad5177f5f51d8c2414353e07407 51242 remade
        docs/results/information/mappo-pinger-replan-3mps-s0/episodes.csv: 6114f4b7d8f68356ba787e50e5b4c53ecd41549a0555f47b65d2b368e84ced7b 64907 remade
        docs/results/information/mappo-pinger-replan-3mps-s0/results.json: 71773bb59bfd5a453ca00b71cf3255522e18855068a5d333d1fb377776a555d1 8834 remade
        docs/results/information/mappo-pinger-replan-3mps-s0/table.md: 18fffddf09fd509549b7999944794ad42a6438f73b538ff37c1f7f2ec3d3f4d2 299 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-replan-3-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-3-s1 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-3mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-replan-3mps-s1/detection_curves.json: f7557e7c1682c61fadc615fd694e5ca6f86ff70f855bf7ffc6ba9701b25d8551 11270 remade
        docs/results/information/mappo-pinger-replan-3mps-s1/detection_curves.png: 0bf31eb6c055a56afb3702fcb1f92fe3ef31d81d7bf9f96b8eddaee9cd7d93a2 51197 remade
        docs/results/information/mappo-pinger-replan-3mps-s1/episodes.csv: 776e3b76db53230779bff5783287028dee9f704ce5ac6e01945cdd5261a3da50 64913 remade
        docs/results/information/mappo-pinger-replan-3mps-s1/results.json: fc6b2807e3f3a343ed966fb21ae4747e37c0d98f5c555e6f326bbd737581980f 8863 remade
        docs/results/information/mappo-pinger-replan-3mps-s1/table.md: b85367d663913201da45a4fc995f8ca23919f4f089939fb6ea2b753beace7c0a 299 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-replan-3-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-3-s2 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-3mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-replan-3mps-s2/detection_curves.json: 22897b288338d5d8f3c41a02b064643288e0af1b5a2a633f49af11cabeb08e2c 11275 remade
        docs/results/information/mappo-pinger-replan-3mps-s2/detection_curves.png: 8f4c6bb1d55620d04edd340889960afa0b5c1d3eb0eb03bbcf8187277756acfa 51337 remade
        docs/results/information/mappo-pinger-replan-3mps-s2/episodes.csv: a4de46d196405a4d6e1872e97055cd83bd0ebe255ac0f5db1f6f4cf5e0fd2e3f 64922 remade
        docs/results/information/mappo-pinger-replan-3mps-s2/results.json: 8ef67415d21ac42c0be70f802f3b23846fa58e1ae9d7d8b5dfe10dc6ae1af4a8 8835 remade
        docs/results/information/mappo-pinger-replan-3mps-s2/table.md: 1fd2b559f8e5e04c893453d7560ef702f3d8805030af76aebcc5ef48975b26f7 299 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-opt-1-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=optimized && matsmi evaluate
        --policy runs/mappo-pinger-opt-1-s0 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-opt-1mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-opt-1mps-s0/detection_curves.json: 2801b765199cdf6105d810c62e462cacdc0b017118140305ca437cfd57ed1656 11256 remade
        docs/results/information/mappo-pinger-opt-1mps-s0/detection_curves.png: cc42ea9ea2c2ab30c72fe7dcd60700fe1c005fe3c311b38378710fd47bada313 51764 remade
        docs/results/information/mappo-pinger-opt-1mps-s0/episodes.csv: e3309cf18e92d41ab9433f4dccfad09145bc750500b4acad6f1233e5280877f9 61889 remade
        docs/results/information/mappo-pinger-opt-1mps-s0/results.json: 23929f61da0520cfe9572d39a5f1f3b40838e9ef1fe4ed492d9ec5cfe4dd21b5 8819 remade
        docs/results/information/mappo-pinger-opt-1mps-s0/table.md: a5b61927255b299915b7dbf913ace8ea16ffbc32904d444a81c4005973d9344e 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-opt-1-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=optimized && matsmi evaluate
        --policy runs/mappo-pinger-opt-1-s1 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-opt-1mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-opt-1mps-s1/detection_curves.json: 3c050caeb9ef1b5f1b628ad2a021500d897e03fac29e973509bfb96bfd8764af 11267 remade
        docs/results/information/mappo-pinger-opt-1mps-s1/detection_curves.png: 4480d858d1c05238561c7a08cb940cfc0beb48e44dca6d13b08ee37ba486ee32 51600 remade
        docs/results/information/mappo-pinger-opt-1mps-s1/episodes.csv: e8ea1c2e788e0fe920c6ceebcc59f60db86fa8cf7edb4f54da3ab790577c0d90 61889 remade
        docs/results/information/mappo-pinger-opt-1mps-s1/results.json: 02883c89935982834cd67694e1fd3cfb018a029725d32ee93046de4c7bab2bb2 8834 remade
        docs/results/information/mappo-pinger-opt-1mps-s1/table.md: b159a5de17dffa612db7181195111407459a1565533184ded56ace099f780091 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-opt-1-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=optimized && matsmi evaluate
        --policy runs/mappo-pinger-opt-1-s2 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-opt-1mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-opt-1mps-s2/detection_curves.json: 3df5e6118a6dc5130380b487a1e2b989c31dc11678658ffd87c81fefaffec802 11261 remade
        docs/results/information/mappo-pinger-opt-1mps-s2/detection_curves.png: eb309fe2c9e70e96a0aea0c58063ea9b65028bf15869dc524c589cacca8f0893 51922 remade
        docs/results/information/mappo-pinger-opt-1mps-s2/episodes.csv: 82b1f9683a1481d3924ad79d0cc438012a53ae7d2d3df63b3a3b7a6ae876ecd8 61734 remade
        docs/results/information/mappo-pinger-opt-1mps-s2/results.json: 166a81e49fbf48353d16a7a07791b0141f79367a4d6e11dcc4ca4cf02054b26f 8824 remade
        docs/results/information/mappo-pinger-opt-1mps-s2/table.md: ad0f854c0544338a6658e44f8e13243b2ff576706486923144d77e7ae4efc68b 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-sectors-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-3-s0 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-3mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-sectors-3mps-s0/detection_curves.json: 8382aa8e84ab5893e6e029e550b6436d73eeeca2b04ef7d7fa460305fe610a31 11279 remade
        docs/results/information/mappo-pinger-sectors-3mps-s0/detection_curves.png: 111d0db49870c54331dfc6a1d808167338a484dff9c7e706c6b801a34cee08f3 51271 remade
        docs/results/information/mappo-pinger-sectors-3mps-s0/episodes.csv: dadadd595db014148cd4c1e6564de9c0e52ab68e7e295e197638b402888f60ff 65797 remade
        docs/results/information/mappo-pinger-sectors-3mps-s0/results.json: 7008e8c0a0e1450692cdafaf9664a723806a764facf2415a57efc1e3736182c5 8848 remade
        docs/results/information/mappo-pinger-sectors-3mps-s0/table.md: cf8a85af4dc22424b139a9aac809c3c8edda7aa8e97985f878c1341e570b7848 300 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-sectors-3-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-3-s1 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-3mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-sectors-3mps-s1/detection_curves.json: c22b050875607493b3542ed7b14f35482b2a135cc0755a46f3aa4b2c294a14eb 11274 remade
        docs/results/information/mappo-pinger-sectors-3mps-s1/detection_curves.png: 356e725224fbd57e110d980d156a8b7ff4282c70be805c7223e109aade67c2d7 50967 remade
        docs/results/information/mappo-pinger-sectors-3mps-s1/episodes.csv: 8a2454b8a6dca09a9719921fb98ab6d33d05b10e86ec823458902e59a4642afa 65803 remade
        docs/results/information/mappo-pinger-sectors-3mps-s1/results.json: e127dbeeeb9c9094c4c91876c339980115f9043e59c0560b8504683d9e6e45c9 8842 remade
        docs/results/information/mappo-pinger-sectors-3mps-s1/table.md: b954f0b7bd76fe86b7cc9261ad8a10312b6adc3135f9e2a26226f59c1fc323e4 300 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-sectors-3-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-3-s2 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-3mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-sectors-3mps-s2/detection_curves.json: a876ccd342eaa7ddc320ba026223eec5ade21c9ea33056f90f768c6bd7eaf48d 10948 remade
        docs/results/information/mappo-pinger-sectors-3mps-s2/detection_curves.png: 23da01a173c721ab31247e2eb7a7ee90cc06337dacceaff54c2037a228e4d3b5 51379 remade
        docs/results/information/mappo-pinger-sectors-3mps-s2/episodes.csv: f8e4c206c4d2aeb12c69cb133aaf4322670c97da887b9951342a36fe7e7c4653 65794 remade
        docs/results/information/mappo-pinger-sectors-3mps-s2/results.json: 69ed9361848e8ca7a63a05ea0eb0fb2ea67d0b037ad35bbf8b3af5a9fe60d65a 8516 remade
        docs/results/information/mappo-pinger-sectors-3mps-s2/table.md: 86b5adefd60cc8f67c9b753c4a7c36a93a488f072fcd53f55ea08785511831fd 300 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 400000 --seed 0 --run-dir runs/mappo-pinger-sectors-long-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=50000 --train-set checkpoint_every=10000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-long-3-s0 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-long-3mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/information/mappo-pinger-sectors-long-3mps-s0/detection_curves.json: f997c8bd76f1064b902a665c828f3aa74e5fe454499aa028e3f0fbb73f145a1f 11281 remade
        docs/results/information/mappo-pinger-sectors-long-3mps-s0/detection_curves.png: 1a0c7cf32711a49f8ff59369a5e3a2f5a05b56d962903ae1367a80a75184ce8f 51458 remade
        docs/results/information/mappo-pinger-sectors-long-3mps-s0/episodes.csv: ac53e481b881d77f9140a456a7004bbbb4ea6333164b2c3a34599a40fd6c6162 70798 remade
        docs/results/information/mappo-pinger-sectors-long-3mps-s0/results.json: 5e9f2dcb2c55383dcc88b0de448ab7cc400577cecb631f453128ab7ce987a42b 8861 remade
        docs/results/information/mappo-pinger-sectors-long-3mps-s0/table.md: 34b15b1fd845d195b74f928dddfca29eb22c984f6553a06a0044017afb0dc7a5 305 remade
  information-pinger:
    regenerated_at:
      commit: 74bfe4d
      date: '2026-12-21'
      command: python -m studies.regenerate information-pinger --update
    steps:
    - command: python -m studies.information --worlds pinger --episodes 1000 --seed 7 --ablations --out docs/results/information/pinger.json
      files:
        docs/results/information/pinger.json: 605174f86dbee199c5a547d7790e5b4d01f5d073171527186326051388c0cb1b 7951 git
  information-pinger-2mps:
    regenerated_at:
      commit: bdf2fd4
      date: '2026-12-21'
      command: python -m studies.regenerate information-pinger-2mps --update --train
    steps:
    - command: matsmi evaluate --scenario pinger --target-speed 2 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/pinger-2mps-optimized
      files:
        docs/results/information/pinger-2mps-optimized/detection_curves.json: 7eb28ad13f1a27f42597e361c54ebe6d3a6d2feaa53c209c98c82fb3d2e7e2f3 11252 remade
        docs/results/information/pinger-2mps-optimized/detection_curves.png: b1a8b6539b5f599756332446007043e11a0c8fdb46015ef5aa50d7c7df5b6f73 49057 remade
        docs/results/information/pinger-2mps-optimized/episodes.csv: 0d2cbd14afab5f1dc10eff424bc71898d8fac3d92d8af5e9589381f796ab7042 42836 remade
        docs/results/information/pinger-2mps-optimized/results.json: 36df585b187ed4d6e8734ef4837bd9aef42894fd84ccc4d73022b3fe9235de70 8707 remade
        docs/results/information/pinger-2mps-optimized/table.md: 1aa969c1c2326751df7f2422a1a76ce2a0b8e61e6ae219db5d920a0560472849 276 remade
    - command: matsmi evaluate --scenario pinger --target-speed 2 --policy replan --episodes 1000 --seed 7 --out docs/results/information/pinger-2mps-replan
      files:
        docs/results/information/pinger-2mps-replan/detection_curves.json: 65b45b3ac1e17be1d1c93e7a43560be72cd802e922263fb641d5df0fdb3744d4 11245 remade
        docs/results/information/pinger-2mps-replan/detection_curves.png: f3313cab7af1621979375d5d2dbca24f67373f9cb66e18bbdcbdeea9aa866066 49780 remade
        docs/results/information/pinger-2mps-replan/episodes.csv: 84c9f999e9af3382aab524f53bc5d66855794443fc91184aad618da8812edff0 38112 remade
        docs/results/information/pinger-2mps-replan/results.json: 14a72d56ba19c5f6c515fbedab8e705b5bac3c2dd2522e5d877149ca990b6e57 8668 remade
        docs/results/information/pinger-2mps-replan/table.md: 25df232c671c85a5285a9c8bac63af37b471b27267d9cc7ebd30d55572774156 273 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-sectors-2-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-2-s0 --scenario pinger --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-2mps-s0
      files:
        docs/results/information/mappo-pinger-sectors-2mps-s0/detection_curves.json: 4a3cebe074b8e07d71f8fa6f1eace8b4c34ca5698c06d9ecebf86b607f53a5eb 11276 remade
        docs/results/information/mappo-pinger-sectors-2mps-s0/detection_curves.png: fadd63ceb2a883894c8d0d3f06fa02d30df808ddd4924b87581152e15f6818fe 51824 remade
        docs/results/information/mappo-pinger-sectors-2mps-s0/episodes.csv: 604ffc7795aad293c786d373423af5ad7e4ed8cbdf50084221bc7281cdaeb504 65103 remade
        docs/results/information/mappo-pinger-sectors-2mps-s0/results.json: 9c7ace6cd30b40cf9f175798c8526372002e2c09947f8d1800b8d601861bd66e 8884 remade
        docs/results/information/mappo-pinger-sectors-2mps-s0/table.md: e4a0becd9eff18d0eba028e606a8bb0139acb40f0ad52f52301916b0d388fa76 300 remade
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
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-warm-1mps-s0/episodes.csv: 0ad9041f04df82eedc432a16b8361380c260ecc9b3fb9994c04787d9153e7db5 57007 remade
        docs/results/mappo-warm-1mps-s0/results.json: 376bc29b69e8167122517ccfdf37e32df29249beeca6d2510fdad94c6105fd6c 8289 git
        docs/results/mappo-warm-1mps-s0/table.md: 5557f0dbc12d018a823fff2c4968f996a33c58003810e9460e231b4d00c900c0 291 git
    - command: matsmi train --algo mappo --target-speed 1 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-warm-1-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-1-s1 --target-speed 1
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-1mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-warm-1mps-s1/episodes.csv: 7b7c7942eaf87fa36b02fa0c75cc50ca4403a5d8bb6c8ac54331436ba55bbd83 59924 remade
        docs/results/mappo-warm-1mps-s1/results.json: be38ff8878b87579f7b2399954b2da0e008c7ae58bd2b462acba54148bfd4e33 8474 git
        docs/results/mappo-warm-1mps-s1/table.md: 729b70a857d7f0f2650e6199ae1470df38f1ac013bb4c5d6fb1b818c328b47ca 294 git
    - command: matsmi train --algo mappo --target-speed 1 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-warm-1-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-1-s2 --target-speed 1
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-1mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-warm-1mps-s2/episodes.csv: 718946a36e54003e5bf8788ba75f8db48c42219f1efd08e0b7494994a826b466 60029 remade
        docs/results/mappo-warm-1mps-s2/results.json: 8751e09d239738c2d5453226e629f3bbda21d047c5f8bd9ad96b19b49ab1ee88 8424 git
        docs/results/mappo-warm-1mps-s2/table.md: b4c7aecfd46cc38159e20ce22d4ec13a717edd228d237138fd369811a195b538 294 git
    - command: matsmi train --algo mappo --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-warm-2-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-2-s0 --target-speed 2
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-2mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-warm-2mps-s0/episodes.csv: 7425b4a2efeae2b50023e34b4419ad14b06d062e0c6e1b5ac2f9b628825961e0 60862 remade
        docs/results/mappo-warm-2mps-s0/results.json: 796ea6fc98375b19a81d966401098292dd0563696a321ac413d5188a7df56535 8459 git
        docs/results/mappo-warm-2mps-s0/table.md: 794ffa0cd9d52689937e196fe8c926ce7ce79790ff385eda1640963846e2e475 294 git
    - command: matsmi train --algo mappo --target-speed 2 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-warm-2-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-2-s1 --target-speed 2
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-2mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-warm-2mps-s1/episodes.csv: fdc990302cc8bf335595d71518f69c0bb5186d76b894de11106bd52f5742ad03 60922 remade
        docs/results/mappo-warm-2mps-s1/results.json: ed183830fc403f2bdcdb71bf8b3ee0d5da0b1353fa3062095577ce1ced8a9c19 8216 git
        docs/results/mappo-warm-2mps-s1/table.md: f3eec57afbf7a9501b71337da25903d1ec30f2f25db107b79b5d319f59ab9eaa 294 git
    - command: matsmi train --algo mappo --target-speed 2 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-warm-2-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-2-s2 --target-speed 2
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-2mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-warm-2mps-s2/episodes.csv: 568bacdb9ecd3fee463c2f645afefd34db7b0ffbc522aa2033caba0fd368759d 60930 remade
        docs/results/mappo-warm-2mps-s2/results.json: dbe0cbb8a46e2510bc8f3c36dd6a7079be145b08e1b8a998a7d30135d435cd01 8453 git
        docs/results/mappo-warm-2mps-s2/table.md: 7a7a4e64f18dc00ec7cb445b55b07c80b8f0469251820af70a07fe3f59ac1446 294 git
    - command: matsmi train --algo mappo --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-warm-3-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-3-s0 --target-speed 3
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-3mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-warm-3mps-s0/episodes.csv: 5ca7ebc0d8330a7064a3ca41dcfa1570b9073ecd094e1c95d9553dfdb300e7ca 61295 remade
        docs/results/mappo-warm-3mps-s0/results.json: f0f039f82aeb7de7bee43373ba04421d78175eef83428d60999da513bf4f4960 8419 git
        docs/results/mappo-warm-3mps-s0/table.md: 3d5f2cb34cf7083f51a9611f1d6d7e3650e6488493d4b0b3897cf1bdfa45d806 294 git
    - command: matsmi train --algo mappo --target-speed 3 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-warm-3-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-3-s1 --target-speed 3
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-3mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-warm-3mps-s1/episodes.csv: 0d0d88da297bb9b4782a647e68acec86c06dbccf904bcde2bd5c8c07b8732020 61274 remade
        docs/results/mappo-warm-3mps-s1/results.json: a1286eb3de2d9724aa88e849ec38d474bfcd92cddb4a6ab93c3a021b810a141a 8466 git
        docs/results/mappo-warm-3mps-s1/table.md: aff865fea0072e07fc6cd096dab43c69d8c8f7acf4d8f5e1e36d18d79bcb2834 294 git
    - command: matsmi train --algo mappo --target-speed 3 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-warm-3-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-3-s2 --target-speed 3
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-3mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-warm-3mps-s2/episodes.csv: 2c17ed44185261753e7e446286c4cf184fa412ed268cff95380a70b0baba5bad 61286 remade
        docs/results/mappo-warm-3mps-s2/results.json: df15cd43b86561e646c780af7b918669469da0834dc4d4083c9af58381fa70cf 8459 git
        docs/results/mappo-warm-3mps-s2/table.md: 860f0e8bbae4a7e9e977e12c3e06e0d6ed1b6be9c0f0990aa11989955db3143b 294 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --episodes 2000) --run-dir runs/abl-bc-only && matsmi evaluate --policy runs/abl-bc-only --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/bc-only
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/bc-only/episodes.csv: 906cc05c614f0a20401efb052a7d6c9d0b721bdd23696376837e93a0438132e6 52001 remade
        docs/results/mappo-ablations/bc-only/results.json: c39057e2bdfd8a043b926bb52709859f5077c77ff1614362d51113ad44e992a2 8435 git
        docs/results/mappo-ablations/bc-only/table.md: 1c9608232e533771c3dcb464508d43b516c0af0b253c4ad81fc5d378b8e1bf21 286 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set warm_start=none) --run-dir runs/abl-no-warm && matsmi evaluate --policy runs/abl-no-warm --target-speed 1 --episodes 1000 --seed
        0 --out docs/results/mappo-ablations/no-warm
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/no-warm/episodes.csv: c2e1daf6d157349ad75bdc56c0e2e6c67995c1b584b699ada27e99be7ab3bf11 53028 remade
        docs/results/mappo-ablations/no-warm/results.json: 2e14d737efd7ee9166b2b2add7ec336a89241f15b5ceba3b31d52ded6ea73369 8440 git
        docs/results/mappo-ablations/no-warm/table.md: 78b7d217cc1e7dfc29037881eb44865fcf6cb96e9e87dbe7f61814b69b9ca9da 286 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set warm_start=none --set observe_step_fraction=false) --run-dir runs/abl-no-step-fraction && matsmi evaluate --policy runs/abl-no-step-fraction
        --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/no-step-fraction
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/no-step-fraction/episodes.csv: 7861770b5ba5b0e51ab5257252ce3234145505d6d567e94fb495c1cd92b08b56 62114 remade
        docs/results/mappo-ablations/no-step-fraction/results.json: 292dd81766969386bafc22e7cd8c047e98830a8351eea0323277237a7c85fd11 8424 git
        docs/results/mappo-ablations/no-step-fraction/table.md: 42b757a7d71ce0b90e1c0699c55aedcfbde372936fa8094b52e80dbdf5061636 295 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set warm_start=spiral) --run-dir runs/abl-warm-spiral && matsmi evaluate --policy runs/abl-warm-spiral --target-speed 1 --episodes
        1000 --seed 0 --out docs/results/mappo-ablations/warm-spiral
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/warm-spiral/episodes.csv: 12a71712138fb8a0fec8cd2039664f487f74166c97c85e934dd2e2533ba2710a 54151 remade
        docs/results/mappo-ablations/warm-spiral/results.json: bf1e39b5e866ab86423fd2de40640db183bcd0358469631bf6d4587200004702 8328 git
        docs/results/mappo-ablations/warm-spiral/table.md: 507eb76c979b06756af430c1b3d259fb6c6928560534895331ead2fdee5c4c49 288 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --set reward=paper) --run-dir runs/abl-paper-reward && matsmi evaluate --policy runs/abl-paper-reward --target-speed 1 --episodes 1000 --seed
        0 --out docs/results/mappo-ablations/paper-reward
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/paper-reward/episodes.csv: bcdf283bebc6610e4239d088839173e617f3d5558ca7ce2d81037e1597fe977e 56962 remade
        docs/results/mappo-ablations/paper-reward/results.json: 692a47f5abca15c6930f291b2f85fcbd39c673d71f833631c69993e0af23cfdf 8458 git
        docs/results/mappo-ablations/paper-reward/table.md: f6d2891a39ba1b91444967ed2cb049c534b9c15cb73ccdfc3c0a9a006af7fd56 291 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set ppo_gamma=0.95) --run-dir runs/abl-gamma-0.95 && matsmi evaluate --policy runs/abl-gamma-0.95 --target-speed 1 --episodes 1000
        --seed 0 --out docs/results/mappo-ablations/gamma-0.95
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/gamma-0.95/episodes.csv: 32f39049923fd05312d1ca753493bb214a311b24a2502739e99bbea215479f0e 54929 remade
        docs/results/mappo-ablations/gamma-0.95/results.json: cace382d750367a245514a86a2c5e24241a2e0fff03607ff2ea5c8d87b2461c9 8454 git
        docs/results/mappo-ablations/gamma-0.95/table.md: 6a595b0f90192f626e72ec89bdfd0cdabd2b3f7bb480f251bd28e4dc7cf3bf98 289 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --algo ippo) --run-dir runs/abl-ippo && matsmi evaluate --policy runs/abl-ippo --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/ippo
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/ippo/episodes.csv: 99d4ad9f4800b43652b6360dd1f62ae961f1f1d5e9d1059401a2f1789dc93885 47893 remade
        docs/results/mappo-ablations/ippo/results.json: 24c624b8fc7b803e68be4f3a5750df4121e24101691879ec0252da89ab9a70ea 8439 git
        docs/results/mappo-ablations/ippo/table.md: d9d3d8adf1b163756e1b0f1d0677b0699427ab6ce3e163ccf1e72cc78f1153e7 282 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --algo ippo --seed 1) --run-dir runs/abl-ippo-s1 && matsmi evaluate --policy runs/abl-ippo-s1 --target-speed 1 --episodes 1000 --seed 0 --out
        docs/results/mappo-ablations/ippo-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/ippo-s1/detection_curves.json: d53269e16b37f7431827c4513dd7acc5a8193d3bdacbb638bd98c8d544b6eeab 11228 remade
        docs/results/mappo-ablations/ippo-s1/detection_curves.png: b2e33596d4e1197a50df15bfb8704ff670cf8b126ead0ea1e3502926f5ea4c5c 49623 remade
        docs/results/mappo-ablations/ippo-s1/episodes.csv: 75867a7858cae122249a27f37824df876ab1a8aa5890c3c9eac69073b723e705 50885 remade
        docs/results/mappo-ablations/ippo-s1/results.json: 727c97ef99c6f94e2b569d3b48fd29e1bfd729d0d2aaa67d4259243b9f96c4f4 8606 git
        docs/results/mappo-ablations/ippo-s1/table.md: 7fc0b923e4829b17289c546c19955eaf0df451d865e4119d5eddba8c537f627d 285 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --algo ippo --seed 2) --run-dir runs/abl-ippo-s2 && matsmi evaluate --policy runs/abl-ippo-s2 --target-speed 1 --episodes 1000 --seed 0 --out
        docs/results/mappo-ablations/ippo-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/ippo-s2/detection_curves.json: 28882e62a41c0a9d2c93f373b9ad2c755ab37f024ed9a7ce0a351e11fd8dc481 11243 remade
        docs/results/mappo-ablations/ippo-s2/detection_curves.png: c28a746627e45a8b15116c20fda411d5b2e23fd9c67e0c1dac2bea9df75a166a 50824 remade
        docs/results/mappo-ablations/ippo-s2/episodes.csv: 16a1227a9cd2acd75d30f84c076abbea4379a4c3834c22a78661856bdc786c25 51122 remade
        docs/results/mappo-ablations/ippo-s2/results.json: fb99e478789df350bd9f249648cfb4c789b8b495228b88bad1aea7cd918cfe38 8631 git
        docs/results/mappo-ablations/ippo-s2/table.md: c0d12a47541147942de22818fae4722c898228320d6ef73b9d5e721c6a1502b9 285 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --num-envs 256) --run-dir runs/abl-envs-256 && matsmi evaluate --policy runs/abl-envs-256 --target-speed 1 --episodes 1000 --seed 0 --out
        docs/results/mappo-ablations/envs-256
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/envs-256/episodes.csv: 60f0075fea54afebc92d432b595ab9e723f3e93a68ce5d87678f79ceafa139dd 53074 remade
        docs/results/mappo-ablations/envs-256/results.json: 83e6fa4bcc0c83d1fd3e6a2f6db9826149b5391ed5d46959512a2c57ba9f2e5c 8426 git
        docs/results/mappo-ablations/envs-256/table.md: 7d42b02a37a0b33a13701c1ab374230f6d33cf71627ca6369ce5cbdd5dd5d485 287 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --set observe_belief=true) --run-dir runs/abl-belief-obs && matsmi evaluate --policy runs/abl-belief-obs --target-speed 1 --episodes 1000
        --seed 0 --out docs/results/mappo-ablations/belief-obs
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/belief-obs/detection_curves.json: 224afd851358fecc92dd65ca93de0ea258b5f9d7b49b9e05cbc27312bc688eb6 11256 remade
        docs/results/mappo-ablations/belief-obs/detection_curves.png: afc7365648d24a924ddae3f93763a55f4a325eabb11c0729a5ee0bbaec398fdd 51366 remade
        docs/results/mappo-ablations/belief-obs/episodes.csv: 57e6e4b32da0c9aeb41bce83bb4e5a13c967402338d0e19d29344152495cb35e 55057 remade
        docs/results/mappo-ablations/belief-obs/results.json: 87c56eca429095492332310c6d85cb2b4795756d4ff1574b06aab78df5f67d88 8645 git
        docs/results/mappo-ablations/belief-obs/table.md: 8ad1c5a565b97f757a1bba6a9ba1e769bd96aaea3188cdeef2b86720bc3ec6c9 289 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --episodes 300000 --train-set init_action_std=0.3) --run-dir runs/abl-long-finetune-std0.3 && matsmi evaluate --policy runs/abl-long-finetune-std0.3
        --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/long-finetune-std0.3
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/mappo-ablations/long-finetune-std0.3/detection_curves.json: 377b86029fe187fa335ddb3718040875b863bcdda3346f6c1a86f9fcdbdb3f2b 11249 remade
        docs/results/mappo-ablations/long-finetune-std0.3/detection_curves.png: 81af02dadbeef3e776780da5ab2a2a5f9d353951703fd782c9294868354e31c8 50844 remade
        docs/results/mappo-ablations/long-finetune-std0.3/episodes.csv: b20b4f80775758a79e39b51f872c334f61c3900d0f7abeae7c1d9674ddfaa924 53975 remade
        docs/results/mappo-ablations/long-finetune-std0.3/results.json: 6e2d53d2f930e958579d7a4973a89798a6f099926f2686c6bd55676462acae51 8627 git
        docs/results/mappo-ablations/long-finetune-std0.3/table.md: aea17151799db48aa07a292562b2ea1c871d99f1abf7e609e72a894e22c2c97b 288 git
    - command: python -m studies.learning_curves runs/mappo-warm-1-s0 runs/abl-no-warm runs/matsmi-1 runs/maddpg-1 --labels "MAPPO, warm start from optimized" "MAPPO, no warm start" "MATSMI (paper recipe)"
        "MADDPG (paper recipe)" --out docs/results/learning_curves_1mps.png
      regenerated: false
      why_not: needs four training runs (runs/...), and wall-clock times of this machine
      files:
        docs/results/learning_curves_1mps.png: 5d979381686f933afca65cd11e824a3e7aaf89186c926bc540a73a1bb648070d 99967 git
  paper-table1:
    regenerated_at:
      commit: abac8e9
      date: '2026-12-21'
      command: python -m studies.regenerate paper-table1 --update --train
    steps:
    - command: matsmi reproduce --preset paper --out runs/paper --workers 2 && cp -r runs/paper/table1.md runs/paper/results.csv runs/paper/grid.yaml runs/paper/timings.csv runs/paper/figures docs/results/paper/
      files:
        docs/results/paper/figures/detection-1mps.png: 40bca75a14b6bf293a60ce28a98ad02f70356900788c536fe679cd5ff9fc8a01 76397 remade
        docs/results/paper/figures/detection-2mps.png: 3cb1a09094a6738ad4c3ba2943102e2384a6da582ecd120b8624812ea310d944 67005 remade
        docs/results/paper/figures/detection-3mps.png: 5e821023f792096974cbd9121808b78a701b442a0a27b56de6e3cfc0bce248f3 64278 remade
        docs/results/paper/figures/learning-1mps/fig3_learning_curves.png: 2d5720e1544bcac3f5dde41c730b6409fc2ebba2248c834157a5224b7f2dc2e6 177004 remade
        docs/results/paper/figures/learning-1mps/fig4_matsmi_vs_maddpg.png: fb9e7f8156433392a0feb62535d6aa74c2d760d17d31cb7e0236a20dc29f8bce 126088 git
        docs/results/paper/figures/learning-2mps/fig3_learning_curves.png: 2e866650953e6fac8755b24a77c050f4b00dc53ec0f2776fec741d98fc509a71 188675 remade
        docs/results/paper/figures/learning-2mps/fig4_matsmi_vs_maddpg.png: 91cf09f46371572bc163bb7392419f04fbdfc165757016ada65bcc0a5908bbcb 134334 remade
        docs/results/paper/figures/learning-3mps/fig3_learning_curves.png: 859cffd211d16fa3d2fc053e0adb2cecccb0651cd68a031eb53b1ee48ebc3f2f 181059 remade
        docs/results/paper/figures/learning-3mps/fig4_matsmi_vs_maddpg.png: a5ee1c74b36e68581c860ae69b1607a7161507fc2f16e36bd592b880dbc4ca97 131496 remade
        docs/results/paper/figures/paths-1mps-bayes.png: c801cf371e3e2a7c40800a309880e24ea0f3cc518bea29344b516e2e00c15c17 38404 remade
        docs/results/paper/figures/paths-1mps-maddpg.png: 8cd5dbac4aef65614479ff37f9a16f793b29e69107777b1f98383996bba86309 79752 remade
        docs/results/paper/figures/paths-1mps-matsmi.png: 559c4122addae5a6e472bcdb6155fe22e8584b004276735fbdc0cba2ece8c633 90333 git
        docs/results/paper/figures/paths-1mps-optimized.png: d8feb6f2c668cf35a6270a9686c79e10128384a5104936141b3eaf3fe9501b68 34183 remade
        docs/results/paper/figures/paths-1mps-random.png: 46473990cbbbf272d09e936195b7d8d3beddb1ca6d9fa071dce5a486e5e82c52 186259 remade
        docs/results/paper/figures/paths-1mps-spiral.png: 691c800085c1dd20b19d7f98579fc14e34f5405aec279364dba79d1c0c164642 48811 remade
        docs/results/paper/figures/paths-1mps-sweep.png: 06b6251f0908d8f12125897cecbab4eed7f0620843902348cc29dcf53cad1f39 39926 remade
        docs/results/paper/figures/paths-2mps-bayes.png: ee36b85aab29f2ec9ec4f8123775275c6fee46847e68dec38b49896e5e02c1a8 51722 remade
        docs/results/paper/figures/paths-2mps-maddpg.png: 4089f31d600299fc15ba88fee92d0b4af0bf9e544e8c7e2a7fa20400b96af908 45137 remade
        docs/results/paper/figures/paths-2mps-matsmi.png: 472489edb492931d428c2613f31fbea0523fff69013910f86aa363b34d35dff0 44368 remade
        docs/results/paper/figures/paths-2mps-optimized.png: 2f10ac11fb5b5bd9cda1ac2b9372f221f3d9f267ef54bed1bf78f1bd3b87b2c5 37100 remade
        docs/results/paper/figures/paths-2mps-random.png: afcbbbed59fceb0aaf493151685ba1cab5ce4ff8bfabcd1865311a450a89682e 53603 remade
        docs/results/paper/figures/paths-2mps-spiral.png: 2e9df479d9ac1545ed514c33b3e50f3a1ef9edcbec51a45e59470d8c53097f4c 35741 remade
        docs/results/paper/figures/paths-2mps-sweep.png: b0fbda73c88e25833ba5702ceaf50ce91938fa734e2b25f728afd250fe62e377 37414 remade
        docs/results/paper/figures/paths-3mps-bayes.png: aca8a3401a03e663fe55eb33378d3e91c5315b858c49daaf39aac854c522d94a 42458 remade
        docs/results/paper/figures/paths-3mps-maddpg.png: 4571abac0e8dbc10db05c563bae627175b960114be6ab5270e502ad0168ac92d 59802 remade
        docs/results/paper/figures/paths-3mps-matsmi.png: 79a20c299340885ae6f2ecd8fa9fa602a9c589c5183e568ce5015cd6f2d7bb2e 46469 remade
        docs/results/paper/figures/paths-3mps-optimized.png: ec8ea2816ebe2efc903b58ee5551247a94b1811ce995da328629186629e05ac4 35094 remade
        docs/results/paper/figures/paths-3mps-random.png: 985d175366e6d01859376d7ad47b5705b7c9279c251094fc48ec31e7dd2d2ed0 46895 remade
        docs/results/paper/figures/paths-3mps-spiral.png: fd6ed232d9b4428dcaddf540e50f1db0f819d7465017f11d03a4c84e349bb430 35555 remade
        docs/results/paper/figures/paths-3mps-sweep.png: 9f6e2f1e69f6118205f553d82a34e1f81e9bb0e4fd60a4047879da4ab51ba877 33056 remade
        docs/results/paper/grid.yaml: e8130abdf93cb3f14112e3260034187f667b6e2c20f82fc990207274f1fe34d6 358 git
        docs/results/paper/results.csv: 2965c822928f8efebb6777928b39dd0c2f0d64cc6005f82a1b1d8fa7b451f1cf 15393 git
        docs/results/paper/table1.md: 346cad1676682db7b26ba84c685d86d33bc3523c8885ba114a13dbdf1d73a9dc 6660 git
        docs/results/paper/timings.csv: 06baeb0038b197613dc84d54d2a57db827de570b2e383065cbe2eb843515aeae 829 git
  planners:
    regenerated_at:
      commit: 735ecf0
      date: '2026-12-20'
      command: python -m studies.regenerate planners --update
    steps:
    - command: matsmi evaluate --policy all --target-speed 1 --episodes 1000 --seed 0 --out docs/results/plans-1mps
      files:
        docs/results/plans-1mps/detection_curves.json: a0e0b3ae8e9afbe16b709de3bde19a93bf054f79834c063b4fed5c97d28902ab 41406 remade
        docs/results/plans-1mps/detection_curves.png: 37b0668e0e29a6ec016f7c5638f43fb50429524ecdb9f417ae60d144f72ad081 90476 git
        docs/results/plans-1mps/episodes.csv: 2a24b1f53b0396c226106dc4d89c5c7b5a4dbe3f5d2a1c56c493f6d128bf9d76 519358 remade
        docs/results/plans-1mps/results.json: ecf578479c7fc4a4eeb36b42507274a5589ecf6a16abea4698acbba45b847350 82505 remade
        docs/results/plans-1mps/table.md: 193dca3ae30eaab374d88ae91bd08f723f88241cc6c34d1f3243c82d5b0d0188 1272 git
    - command: matsmi evaluate --policy all --target-speed 2 --episodes 1000 --seed 0 --out docs/results/plans-2mps
      files:
        docs/results/plans-2mps/detection_curves.json: ddb05b8521a7f732159ddd585d3b2db98b1632f895ec32ebe8b8d6b5d72900af 41813 remade
        docs/results/plans-2mps/detection_curves.png: c64ef54590af04eb2d4bd8f31a600d9d44243c3262c71d3c62d436ed8b62d92d 77721 git
        docs/results/plans-2mps/episodes.csv: 60654ee3296f885bbce19095109e706c3b14f68a945f9509d87f9060ea1ecd1d 528584 remade
        docs/results/plans-2mps/results.json: 37467abe410123a51089be9f65041be82c3a6e699eac3c6f58feb911b8b14616 82923 remade
        docs/results/plans-2mps/table.md: 8bb38910e79ae37ff95c597af72a2da5ccd883eea65a17fff5beb08768c9eca5 1273 git
    - command: matsmi evaluate --policy all --target-speed 3 --episodes 1000 --seed 0 --out docs/results/plans-3mps
      files:
        docs/results/plans-3mps/detection_curves.json: 6d98c63aa4dc680bd5cfd48e768327a705aa36b36fe780240d99eca37c22001c 41218 remade
        docs/results/plans-3mps/detection_curves.png: d0d0fd7fa1d85dda22776a5f467580d34e55ad19c2a1c9d4eea6702bcfe84a25 73963 git
        docs/results/plans-3mps/episodes.csv: ce5ebac05e4d77efa4db61a8d2968464a185c5b35df5c9e1ac333ea8c0f21d05 533131 remade
        docs/results/plans-3mps/results.json: 55035a0f37138377b9e8a5e2be231be47ceab218bf8e1cb809206b2c163397f9 82325 remade
        docs/results/plans-3mps/table.md: f108a9fcb335ccbe2e7d7f2df1dde326f19740de38a80e2f564bc4eff9491759 1274 git
  plans:
    regenerated_at:
      commit: c3706ab
      date: '2026-12-21'
      command: python -m studies.regenerate plans --update
    steps:
    - command: matsmi plan --target-speed 1 --out docs/results/plans/plan-1mps.json
      files:
        docs/results/plans/plan-1mps.json: 83ea4d8756ad1bc2f9a4eab5c4eb247ecbc27e6489591ce57c00b6bd3fb786eb 15419 git
    - command: matsmi plan --target-speed 2 --out docs/results/plans/plan-2mps.json
      files:
        docs/results/plans/plan-2mps.json: 0b89697a5f18394fab3171d8fba7fb715cf1c9c4efc7140784bf2deb74123d29 14965 git
    - command: matsmi plan --target-speed 3 --out docs/results/plans/plan-3mps.json
      files:
        docs/results/plans/plan-3mps.json: 4dbe7b5a07ff3d59cedae7881adc5c66881faa73ae95b64fd863e732ad66bf93 13940 git
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/plans/plan-file-1mps.json
      files:
        docs/results/plans/plan-file-1mps.json: 7aa3cfed100dc8ccd54cde7af5a9805e12ac9b58e593d455632ddd2bccc8b75e 6998 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/plans/plan-file-2mps.json
      files:
        docs/results/plans/plan-file-2mps.json: 128de88c15e1594849dde36cfac551714c13257db6772a2cf02749e39d6b66c6 6987 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/plans/plan-file-3mps.json
      files:
        docs/results/plans/plan-file-3mps.json: 86be25cf6e2fd84aeddfd75bc3177d7dfd790eec41415c60c17de880d25ea866 6666 remade
    - command: matsmi evaluate --policy spiral --target-speed 1 --episodes 20000 --seed 0 --out docs/results/plans20k-1mps-spiral
      files:
        docs/results/plans20k-1mps-spiral/detection_curves.json: f3c87c9619733a2d0a6021337404c9b910e49d86cee3b77f87ae4ce140faf1dc 11810 remade
        docs/results/plans20k-1mps-spiral/detection_curves.png: 4d2dc0f6297bfdfbbd1477ee4354777b9b13cb7d0b712a6ee55fac5dce0bb07e 50150 remade
        docs/results/plans20k-1mps-spiral/episodes.csv: 903bb4233102637ea9a467018979882a32862f0048a5dc688e9399df86632bd7 809227 remade
        docs/results/plans20k-1mps-spiral/results.json: 620a0a5b296e2e4224e54fd6d1f09876dcfc4dd5df8d0c4a5f3bc5dc45e0b2eb 9164 remade
        docs/results/plans20k-1mps-spiral/table.md: a09abdc3654427c49be4e87292fef8b180b808a5ff74a4b2a2b3627b91315915 300 git
    - command: matsmi evaluate --policy optimized --target-speed 1 --episodes 20000 --seed 0 --out docs/results/plans20k-1mps-optimized
      files:
        docs/results/plans20k-1mps-optimized/detection_curves.json: 6e8e3a60ebece86f037c743a41072b767bc15715c9c981ea377d26c0ad311a76 11844 remade
        docs/results/plans20k-1mps-optimized/detection_curves.png: 7eb8f10ed7be7f7959be83e20d32b3a373832f0d672124c5be195f670732f7dd 50775 remade
        docs/results/plans20k-1mps-optimized/episodes.csv: 8d1a0f78b84cfdf0ccb178f2eec686ba4c35ee2a6ce6c519e2ddfc810190cc1b 866819 remade
        docs/results/plans20k-1mps-optimized/results.json: cbdd22d6ed745a759e32b7687d4e0f3d9947c83b5a190b632bdb2f41ef110301 9207 remade
        docs/results/plans20k-1mps-optimized/table.md: f47f8019090c73fda0aaa9bef6ed1385856d53c27de9186923347ddd6816726a 277 git
    - command: matsmi evaluate --policy spiral --target-speed 2 --episodes 20000 --seed 0 --out docs/results/plans20k-2mps-spiral
      files:
        docs/results/plans20k-2mps-spiral/detection_curves.json: 94f82e223fb2a790e680406105dc29bd300bb21f14a43a6204cee3875ffa175f 11758 remade
        docs/results/plans20k-2mps-spiral/detection_curves.png: 77ce0ed6a23133393f2b8db630ba199d5b1a07ef9ac31b9ccc593908346dcea4 49042 remade
        docs/results/plans20k-2mps-spiral/episodes.csv: bca293ee9e3f53e26131d40c7bcff94da46d454670f2623ad56df1102f02556e 828511 remade
        docs/results/plans20k-2mps-spiral/results.json: ccccf3eee29a065c53eba2a2ee29ba7cc98bb9dd3a76017ac0174b4641eecb04 9113 remade
        docs/results/plans20k-2mps-spiral/table.md: c90f5a680fa5b20f0bdf90484acdab5c70c8a156b47db51f08894aaff923b1aa 300 git
    - command: matsmi evaluate --policy optimized --target-speed 2 --episodes 20000 --seed 0 --out docs/results/plans20k-2mps-optimized
      files:
        docs/results/plans20k-2mps-optimized/detection_curves.json: eb1576a8b2f994c2bcae88d73d8a033ddfab76daf3a71b10466ebb18516e684f 11914 remade
        docs/results/plans20k-2mps-optimized/detection_curves.png: 1bb2ea7c95867d05972f38e5eab0269f810cae212673d847470451dcc6c41e16 48913 remade
        docs/results/plans20k-2mps-optimized/episodes.csv: 36b5735a9be7f5f7be67c993733cdeef4f0d97d97ad78f0bbb5bb326312d0641 886390 remade
        docs/results/plans20k-2mps-optimized/results.json: 8cea3c0d9884d918234eda89680ff2a46d634bf93afa00c4fe3a1012222fc7ea 9299 remade
        docs/results/plans20k-2mps-optimized/table.md: 2bd69f261d3f03dcb9b681833adb5ccafac9793345d89472fc347c7c9deda649 277 git
    - command: matsmi evaluate --policy spiral --target-speed 3 --episodes 20000 --seed 0 --out docs/results/plans20k-3mps-spiral
      files:
        docs/results/plans20k-3mps-spiral/detection_curves.json: 308a99cd36ec3eca5a28ad5df17ede04366eedca6983a764d8d78e2feb31ae3d 11753 remade
        docs/results/plans20k-3mps-spiral/detection_curves.png: b062a892afe94dd5e06fe3b5201831e808c8a85c2864c7d900d8c3d51d85d473 48310 remade
        docs/results/plans20k-3mps-spiral/episodes.csv: 163d6035d7769ee85e88812e671aa0fca4d5968e6dc09696e8e229b8737fee27 838128 remade
        docs/results/plans20k-3mps-spiral/results.json: 9cbce82375c7d378f8a129b58bb2554b226b1770ba2dcf66f895929e31748b37 9121 remade
        docs/results/plans20k-3mps-spiral/table.md: 2d7120e1a90bc08f9fcd2dea95081576bf5ba23713fb389c4f55eb6ba81c1c80 300 git
    - command: matsmi evaluate --policy optimized --target-speed 3 --episodes 20000 --seed 0 --out docs/results/plans20k-3mps-optimized
      files:
        docs/results/plans20k-3mps-optimized/detection_curves.json: 32e7edb2cd64988de6a936c060056609a3b85fde78392f47e60f775882310cb0 11955 remade
        docs/results/plans20k-3mps-optimized/detection_curves.png: a493afaed557a9d436f4684c58ad6436b767bdef186880fc51deb8e56d2721cd 48270 remade
        docs/results/plans20k-3mps-optimized/episodes.csv: ef495561a29c4a894e32e8572c8b9f63ee9e1e916e396646ed81b992a35a5b61 895568 remade
        docs/results/plans20k-3mps-optimized/results.json: 421ec6dea582075d1825fa87f25b09c0454e916da0e1ef27a2005884c48e44f5 9315 remade
        docs/results/plans20k-3mps-optimized/table.md: 169ad9aee5c35fec43b1facf83926d61965e671dfd5b8cc5f90dfe90c2087441 277 git
    - command: python -m studies.plan_results figures docs/results/plans/plan-1mps.json docs/results/plans/plan-2mps.json docs/results/plans/plan-3mps.json --evals docs/results/plans-1mps docs/results/plans-2mps
        docs/results/plans-3mps --out docs/results/plans
      files:
        docs/results/plans/plan_pod_curves.png: 0cb61ecf23d05f3ecede6b8489976a5c4157e7f71e49fca586523aa60fae50a4 23309 git
        docs/results/plans/plan_routes.png: 3258a6c7a8e2d703695623d3caafc8c7ce3baafc9a6de2d373d5cef7c8289709 35077 git
  transfer:
    regenerated_at:
      commit: ff725c9
      date: '2026-12-20'
      command: python -m studies.regenerate transfer --update
    steps:
    - command: matsmi plan --target-speed 1 --set drift=synthetic --out docs/results/plans/plan-synthetic-1mps.json
      files:
        docs/results/plans/plan-synthetic-1mps.json: d28933e89baa9706c5169200f5bb21bcab481bf996d782e3e2e40cac2cc74e86 14840 git
    - command: matsmi plan --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --out docs/results/plans/plan-field-1mps.json
      files:
        docs/results/plans/plan-field-1mps.json: d43fb556eae8cf2f540fd38c6ec4819b02dda6c4b7dcbcd92e2f8dd83f99f2c2 147395 remade
    - command: python -m studies.advected_tracks src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --out docs/results/plans/advected-maracoos.csv
      files:
        docs/results/plans/advected-maracoos.csv: 8e128000cd8d79ef6e1ef638d6a7603e7274ccbc6449ee44b1898c381af6c6a0 8538765 remade
    - command: matsmi plan --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --out docs/results/plans/plan-advected-1mps.json
      files:
        docs/results/plans/plan-advected-1mps.json: f4f7efdc55ae9b5b7f2ee705c337c9d4d44a20f23e6afbbb4925e3b2b29c4d64 13436 git
    - command: matsmi evaluate --policy spiral --target-speed 1 --set drift=synthetic --episodes 1000 --seed 0 --json docs/results/plans/transfer-synthetic-spiral.json
      files:
        docs/results/plans/transfer-synthetic-spiral.json: b4d8f8b9db807f8063d4c47bc87de2cb07493a5ee5c4387351bd3e7581a182df 6628 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --set drift=synthetic --episodes 1000 --seed 0 --json docs/results/plans/transfer-synthetic-plan-1mps.json
      files:
        docs/results/plans/transfer-synthetic-plan-1mps.json: 4f16dc77a5ebb99030619046fbdfed01c7c90a6b3656317c22793c8778955e6f 6990 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-synthetic-1mps.json --target-speed 1 --set drift=synthetic --episodes 1000 --seed 0 --json docs/results/plans/transfer-synthetic-plan-synthetic-1mps.json
      files:
        docs/results/plans/transfer-synthetic-plan-synthetic-1mps.json: a098a13a594dfe2924a1fe961ae898ba04e6127b1d8a47efe8a0d80601ac4128 6982 remade
    - command: matsmi evaluate --policy spiral --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --episodes 1000 --seed 0 --json docs/results/plans/transfer-field-spiral.json
      files:
        docs/results/plans/transfer-field-spiral.json: 1f4f68eec8e9eedda3d667dbfce938a17e26d7c3bd78aaf6437fb880433b992d 6855 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --episodes 1000
        --seed 0 --json docs/results/plans/transfer-field-plan-1mps.json
      files:
        docs/results/plans/transfer-field-plan-1mps.json: 2ad95b5b0cb3031da029a0ecd33c7627605c79ba04fb423c5d30b0d0a16841a3 6980 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-field-1mps.json --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --episodes
        1000 --seed 0 --json docs/results/plans/transfer-field-plan-field-1mps.json
      files:
        docs/results/plans/transfer-field-plan-field-1mps.json: af1bccc6bc6cbdfec9672ce977a76b29dacb3a1beae2566cf2913bdf2cc989c5 7013 remade
    - command: matsmi evaluate --policy spiral --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --episodes 1000 --seed 0 --json docs/results/plans/transfer-advected-spiral.json
      files:
        docs/results/plans/transfer-advected-spiral.json: 6bf260cb83d37b3cf651af52c3f671994448c7f9af877de83f68810c501859f8 6838 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --episodes 1000 --seed 0 --json docs/results/plans/transfer-advected-plan-1mps.json
      files:
        docs/results/plans/transfer-advected-plan-1mps.json: 3290b64a15075949ca13cd011eafd843eb20d26d876cfd92546c28b163c9b122 6797 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-advected-1mps.json --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --episodes 1000 --seed 0 --json docs/results/plans/transfer-advected-plan-advected-1mps.json
      files:
        docs/results/plans/transfer-advected-plan-advected-1mps.json: b0709db0dde985d09ea317bc3c637ed3facabda741cce9aefb0649a32696f687 7045 remade
  varying:
    regenerated_at:
      commit: c3706ab
      date: '2026-12-21'
      command: python -m studies.regenerate varying --update
    steps:
    - command: matsmi plan --scenario varying --out docs/results/varying/plan-mixture.json
      files:
        docs/results/varying/plan-mixture.json: 53364c396c40cc71efb16776c83341b52cca181a2b7496a86671e3a9b38d038c 14840 git
    - command: matsmi evaluate --policy all --scenario varying --episodes 1000 --seed 0 --out docs/results/varying/all-1000
      files:
        docs/results/varying/all-1000/detection_curves.json: b9511248e4e2b300add432d03c63123cdaa8213d7862c7e9148411d180a8d69a 36073 remade
        docs/results/varying/all-1000/detection_curves.png: 3148c0a9a1b1bd4d434f3151fee9d1f637943ce8c56eec7b51f6f98d51ad0575 78344 remade
        docs/results/varying/all-1000/episodes.csv: e9567e5bdc62d25515c079db1614538c38e6437262e1de0d5100d207f32b394d 427532 remade
        docs/results/varying/all-1000/results.json: ddcf0b4e6bb04ec7b99e5fbdcc79f04eb04fa3e1bc95bb9d1ab02e4f00265cac 69780 remade
        docs/results/varying/all-1000/table.md: c50a6c3062e204a416e3cb8062e14ab182634c8dccfbd6fce9d997445b703d3b 1102 git
    - command: matsmi evaluate --policy spiral --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-spiral
      files:
        docs/results/varying/e10k-spiral/detection_curves.json: 8c7c4bee0b976b0e1442966a487598e59324785dea58512cc6fc04bfb2821fa7 11621 remade
        docs/results/varying/e10k-spiral/detection_curves.png: 7354b47ab857b10b27de72bddf64466762613268981c3a42276a5642d604b85c 50300 remade
        docs/results/varying/e10k-spiral/episodes.csv: 88a2dcca252d681d2360e3b7762c181deccdf52d934c638b6b3589b6434e2832 407183 remade
        docs/results/varying/e10k-spiral/results.json: f9dbb5f31a23928ab383bd33cd9577743a76c5c608f95957b32f38f377718634 9067 remade
        docs/results/varying/e10k-spiral/table.md: 7ffafcdf3ba714749ed1ef9c548caf2f4b32a81bf48f4bbf259b570604bafe0c 278 git
    - command: matsmi evaluate --policy optimized --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-optimized
      files:
        docs/results/varying/e10k-optimized/detection_curves.json: b5abe5af82d72e3672c4568fb58d95107c8b9e84e67519a0dc8cd03f5f10d9bf 11626 remade
        docs/results/varying/e10k-optimized/detection_curves.png: 9ec9d50c3487d38ad6ed27406f0f7f90bd9bdc73a0457dfe03871a4b048ef437 50768 remade
        docs/results/varying/e10k-optimized/episodes.csv: ec787e0278c7038fc38a62afd7beabd9bfec36fd8911f64d600a7e7161cd68b6 436253 remade
        docs/results/varying/e10k-optimized/results.json: 2abaf06dbe461d5ce37e83877265f25e9e4cc1b95a53ca4c50c677b3097fb0e2 9094 remade
        docs/results/varying/e10k-optimized/table.md: a991e64e02c863f40820fb46e804bdc3959188601163323e290cb0a1234e6d1c 281 git
    - command: matsmi evaluate --policy optimized-per-speed --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-optimized-per-speed
      files:
        docs/results/varying/e10k-optimized-per-speed/detection_curves.json: c7dd1f6744187a10158085ef10e7a85878f1555bdf29da7eb456b1edf3a692c5 11636 remade
        docs/results/varying/e10k-optimized-per-speed/detection_curves.png: 49f14a8bf1bb3149e651def4ed6299ca45397e611be918e4147ab12d31976d7d 51367 remade
        docs/results/varying/e10k-optimized-per-speed/episodes.csv: 36e2ed38f137bbbef2086ca0307e30f81eaf90044119f5967d9ccd0e3f99fe7d 536156 remade
        docs/results/varying/e10k-optimized-per-speed/results.json: 44a566bbd3a5d55c631602b04b281981d57a877d9cb02c5e5b3adf9fc023ebc7 9114 remade
        docs/results/varying/e10k-optimized-per-speed/table.md: 1f7547c84722e898b9af44df7b278396b42331423ffbaf31b4f96ad17fcc6fc1 291 git
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-plan-2mps
      files:
        docs/results/varying/e10k-plan-2mps/detection_curves.json: fbb133870ce46c04d97875483668876234f6e6d70e18a6c02f427d9165d3969c 11636 remade
        docs/results/varying/e10k-plan-2mps/detection_curves.png: 6b33666904f0b73b921fb1484020e872418c90c118d92ba09aca948dcc4e1f8f 50792 remade
        docs/results/varying/e10k-plan-2mps/episodes.csv: fc3ebe394ebf946f5a0d9dee8b461c04f608bb63f6787b18098ba195f843795e 536337 remade
        docs/results/varying/e10k-plan-2mps/results.json: 6efeb90eb6117a397fddffb7755f1aa71f813cf36bcb5b36e3620729a0c673d3 9266 remade
        docs/results/varying/e10k-plan-2mps/table.md: cf3cf452b8d719662edfb622df02eec09e57c3ae74230f68b6dad35f8b01b4ae 291 git
    - command: matsmi evaluate --policy spiral --scenario varying --set start_spread_m=0 --episodes 10000 --seed 0 --out docs/results/varying/e10k-no-spread-spiral
      files:
        docs/results/varying/e10k-no-spread-spiral/detection_curves.json: 9e81909afd4a735a56926a3ff1cf732cfb0bb87312798f44a585e9903c5a5aab 11629 remade
        docs/results/varying/e10k-no-spread-spiral/detection_curves.png: 84352bca46875d23cc21ba44f6c476f184cc323ca7ddc43d1c6f5ebd5e44a57a 50298 remade
        docs/results/varying/e10k-no-spread-spiral/episodes.csv: f7f2c92affeec44b34f729e635ff0ac2403b19b4a1570e66262fe5985ac8da4e 407312 remade
        docs/results/varying/e10k-no-spread-spiral/results.json: 551728c853341f4a4933f2d14828cd0e9333e66ef69c41be254e4789f3525e67 9083 remade
        docs/results/varying/e10k-no-spread-spiral/table.md: a4618702fdee2af87641150d12e10da18c3ed5f3a1d2e64a6c4aa9389f3dd8a4 278 git
    - command: matsmi evaluate --policy optimized --scenario varying --set start_spread_m=0 --episodes 10000 --seed 0 --out docs/results/varying/e10k-no-spread-optimized
      files:
        docs/results/varying/e10k-no-spread-optimized/detection_curves.json: 82e940adcd1b5c6c0b74df67c8e85a8ebb43006a56f87b70798908d985291054 11630 remade
        docs/results/varying/e10k-no-spread-optimized/detection_curves.png: 4d058d9aa1b797cad5dc4c501bf9e84705afffd2540518e213ff1cd21688a694 50566 remade
        docs/results/varying/e10k-no-spread-optimized/episodes.csv: a7923ca36862ce68fbde8695aeb67a6e6616c6dbbebad52a5ba3aabff4d05620 436587 remade
        docs/results/varying/e10k-no-spread-optimized/results.json: 47c903c7627f0cab78a3e21d50e936611e2760469d91031c55ae5d69575697af 9092 remade
        docs/results/varying/e10k-no-spread-optimized/table.md: 652fdbb9a0ac0a30f9358ca0527c47a3fbf28847f146ddbeb3031caf51ff4a53 281 git
    - command: matsmi evaluate --policy optimized-per-speed --scenario varying --set start_spread_m=0 --episodes 10000 --seed 0 --out docs/results/varying/e10k-no-spread-optimized-per-speed
      files:
        docs/results/varying/e10k-no-spread-optimized-per-speed/detection_curves.json: 47bd5d43a883fef8d822a8cf38d5e28fb4f02739f748aac188ba58f843a670b5 11624 remade
        docs/results/varying/e10k-no-spread-optimized-per-speed/detection_curves.png: 69e5749aec4c54bf2a3aa83908b0c3d5f9ac20115163ddee87b2bf4794888e4a 51335 remade
        docs/results/varying/e10k-no-spread-optimized-per-speed/episodes.csv: 9e11726df291b0d95cf4d935b6316c046e58f66d90fd7c6f5d9d2af56c559819 536246 remade
        docs/results/varying/e10k-no-spread-optimized-per-speed/results.json: d5947fe15ee2463ec51effa8df3f26f05db51ef24c148f6fd60e0bc415c033f0 9088 remade
        docs/results/varying/e10k-no-spread-optimized-per-speed/table.md: 84b38092b28bcde5707490b8519266324d766cdcd93e5e6f92a9f27ad12c064b 291 git
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-1-1.json
      files:
        docs/results/varying/cross/cross-1-1.json: 2690dc644b9a1af8b15e257ecf0af250aca5aeedc0d73c5c8a2f59141f4c74b0 7000 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-1-2.json
      files:
        docs/results/varying/cross/cross-1-2.json: a86667a8c033a1085c22e5979dc297a6708735d1bdb3c853bbd8eac8378c7b45 6809 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-1-3.json
      files:
        docs/results/varying/cross/cross-1-3.json: 501d953791c3b473c34c571af9dcb8eda6794bc08159af6cb7424ddec7354491 6790 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-2-1.json
      files:
        docs/results/varying/cross/cross-2-1.json: f4b65ce15fd5dab6c42bbea872ca67f12df3bb14d11f396e04353c1c5433d5a6 6988 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-2-2.json
      files:
        docs/results/varying/cross/cross-2-2.json: 6d8c4ff72b8581c7a9a1b17fd82503f8a2c459d8338f0a874b9320ee466eb211 6989 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-2-3.json
      files:
        docs/results/varying/cross/cross-2-3.json: bb3c62f94345f4d6947c620ddbfacd914a850aceff5789569f5d8149ec7d8260 6961 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-3-1.json
      files:
        docs/results/varying/cross/cross-3-1.json: 570b2db603a920ac6b5537aeadcf533bf32b3d52c9c33156c3fdf494193a5dfd 6972 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-3-2.json
      files:
        docs/results/varying/cross/cross-3-2.json: 7a79b7ae18e69781a2401165d9aef5c9afb2322fe74b1bfcf4c1ecc50dc9e4e3 6976 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-3-3.json
      files:
        docs/results/varying/cross/cross-3-3.json: 0e85adf3009c987d5ab217900d236fc5e9fe4e82824ff77554b542a9be799703 6668 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 3 --episodes 10000 --seed 0 --json docs/results/varying/cross/e10k-at-3-plan-1.json
      files:
        docs/results/varying/cross/e10k-at-3-plan-1.json: 448ff9d4b716e0feb19ce85b2b77c17d4430a2523e6dfbde208bd97cfe651c8c 7399 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 3 --episodes 10000 --seed 0 --json docs/results/varying/cross/e10k-at-3-plan-3.json
      files:
        docs/results/varying/cross/e10k-at-3-plan-3.json: 911a834c9b14422be92f544023c4b7dc81b40105fc333c15a6e05a6685e48049 7407 remade
    - command: matsmi train --algo mappo --scenario varying --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-varying-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-varying-s0 --scenario varying
        --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/varying/e10k-mappo-varying-s0/detection_curves.json: 011f69103977f5b0d5079b992e2bab2560f2093064768da066f85b48a1be5672 11613 remade
        docs/results/varying/e10k-mappo-varying-s0/detection_curves.png: fd3dceb5e08847c978c5360786034a87c4de3880a55fde86c3f92737a8a56efc 51569 remade
        docs/results/varying/e10k-mappo-varying-s0/episodes.csv: 295d645a265237a248bdd7691fb1e09f3347aec24caa88e7a2121c0604c4e486 586396 remade
        docs/results/varying/e10k-mappo-varying-s0/results.json: 243784e2a4d8a3c3bbc8f92d4064c3a69045274a076206905e25e689513ba587 9102 git
        docs/results/varying/e10k-mappo-varying-s0/table.md: 0a5cd220b279f14ffbdf7d89442fa527be609a51e91488cdd1e969199c0cbe74 296 git
    - command: matsmi train --algo mappo --scenario varying --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-varying-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-varying-s1 --scenario varying
        --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/varying/e10k-mappo-varying-s1/detection_curves.json: 6084951527de73aaef5db81a633d4938c550a5e1e04eb68272a40c8c8ff5cc55 11646 remade
        docs/results/varying/e10k-mappo-varying-s1/detection_curves.png: 1bad8caef78097f7076085a9a331021474ea5b00787957b330177f788f2e77cc 51556 remade
        docs/results/varying/e10k-mappo-varying-s1/episodes.csv: c5390743aedfdc34cbaad4c191495943f26f4b2f64f6296c652f477963158e7d 586677 remade
        docs/results/varying/e10k-mappo-varying-s1/results.json: a894d1c0c88b8f431ccbb74502ec5acfa65df4dc6511af929d3ddf0b1f7a9f83 9151 git
        docs/results/varying/e10k-mappo-varying-s1/table.md: 55d66d7b994a103875392ab262876b7e0f9dad7595d3f5199df8cdf4aacce1a4 296 git
    - command: matsmi train --algo mappo --scenario varying --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-varying-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-varying-s2 --scenario varying
        --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/varying/e10k-mappo-varying-s2/detection_curves.json: 456ea42c0b3711f33a05f61096c4624cc8c7169905a36f50bbc108772996833a 11656 remade
        docs/results/varying/e10k-mappo-varying-s2/detection_curves.png: f9a973bdd623559c588cf46c18cc96cc660d903494bc5f021b8bce0e4db52c88 51620 remade
        docs/results/varying/e10k-mappo-varying-s2/episodes.csv: e696f8ca0b8fe7fda1f602ecd7073b1f795c30e4d6090f1c494f00d2356cb0c1 586582 remade
        docs/results/varying/e10k-mappo-varying-s2/results.json: d688df407f932282d3c42ae25ab5ab7ed515c53ce1f42e2fd270073ac4067bef 9164 git
        docs/results/varying/e10k-mappo-varying-s2/table.md: 39762793c6e659c1cc570387f1e260dea8d94e11ab58e47ca39bf03fce06ec56 296 git
    - command: matsmi train ... --train-set warm_rounds=6 --train-set warm_epochs=20 --seed 0 --run-dir runs/mappo-varying-long-clone-s0 (the recipe above, one change) && matsmi evaluate --policy runs/mappo-varying-long-clone-s0
        --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-long-clone-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/varying/e10k-mappo-varying-long-clone-s0/detection_curves.json: dc84b55e180d1a73219be1be724fb88ba910f0cc6db9143a43f4a78e2e799d61 11655 remade
        docs/results/varying/e10k-mappo-varying-long-clone-s0/detection_curves.png: b5d3a07a2a8d5702ba60ae79f31e4424885258f7519cefaa88d3222b39ce8e32 52268 remade
        docs/results/varying/e10k-mappo-varying-long-clone-s0/episodes.csv: da628b9408cd3051b268dda54cc4dca85c0050646004ffd2ea6ad0ac757d1889 696523 remade
        docs/results/varying/e10k-mappo-varying-long-clone-s0/results.json: 37f77b04b8e166692225b00e031d2a7eec9cc1dc6976f8431c52fe00db090588 9159 git
        docs/results/varying/e10k-mappo-varying-long-clone-s0/table.md: 850ccbeaabfc9eaf874992f828de2ade2484e742291233130aeabacc9aa3249e 307 git
    - command: matsmi train ... --set observe_start=true --train-set warm_epochs=10 --seed 0 --run-dir runs/mappo-varying-start-s0 (the recipe above, one change) && matsmi evaluate --policy runs/mappo-varying-start-s0
        --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-start-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        docs/results/varying/e10k-mappo-varying-start-s0/detection_curves.json: 34b77591520583324b6ce3c8a72505f3b032c8788821fa61ecf44334e6bad074 11643 remade
        docs/results/varying/e10k-mappo-varying-start-s0/detection_curves.png: f1771b4a1d8c44191ca7eef2577a4fbaa1b6980c8174be1348a7921bc7a07b30 51976 remade
        docs/results/varying/e10k-mappo-varying-start-s0/episodes.csv: 09af978f97798829cc0aabb7112cf24db60d45834e14d7d001349b21e1953b7f 646777 remade
        docs/results/varying/e10k-mappo-varying-start-s0/results.json: a1e59059894667dbc477a1d086b616aec9c19cc8918e8079d81e19e0dde183b3 9144 git
        docs/results/varying/e10k-mappo-varying-start-s0/table.md: 860e6375dd9635fa9b05bd8285c422e618a24952ea829e6cdd8482fc852b71fc 302 git
