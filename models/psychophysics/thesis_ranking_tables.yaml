# Ranking confusion matrices of the thesis, ch. 4.3.2 (A. Serio, PhD thesis, Univ. of Pisa):
# rows = true specimen SS1..SS5, columns = ranked as SS1..SS5; 10 subjects x 3 repetitions
# = 30 rankings per condition (ch. 4.2.1, 4.2.3.2). Only the counts are input to the
# reproduction; the stated percentages ("Relative A.", "Total A.") are kept here solely as
# the "thesis" column the recomputed figures are compared with.
tables:
  - id: tab4.2
    condition: casr           # discrete CASR display (fig. 4.12)
    subjects: 10
    repetitions: 3
    confusion:
      - [18, 4, 1, 1, 6]
      - [0, 19, 8, 3, 0]
      - [2, 1, 18, 8, 1]
      - [8, 1, 1, 17, 3]
      - [2, 5, 2, 1, 20]
    stated_relative_accuracy_percent: [60, 63, 60, 56, 66]
    stated_total_accuracy_percent: 61
  - id: tab4.3
    condition: fyd            # FYD without the virtual-reality feedback
    subjects: 10
    repetitions: 3
    confusion:
      - [22, 4, 0, 2, 2]
      - [4, 25, 1, 0, 0]
      - [0, 1, 27, 0, 2]
      - [3, 0, 0, 25, 2]
      - [1, 0, 2, 3, 24]
    stated_relative_accuracy_percent: [73, 83, 90, 83, 80]
    stated_total_accuracy_percent: 82
  - id: tab4.4
    condition: fyd_vr         # FYD with the virtual-reality feedback (ch. 4.1.4.1)
    subjects: 10
    repetitions: 3
    confusion:
      - [24, 6, 0, 0, 0]
      - [6, 24, 0, 0, 0]
      - [0, 0, 30, 0, 0]
      - [0, 0, 0, 24, 6]
      - [0, 0, 0, 6, 24]
    stated_relative_accuracy_percent: [80, 80, 100, 80, 80]
    stated_total_accuracy_percent: 84
