// C++ unit tests run against the LAMMPS library with PLANTCELL compiled in.
//
//   atom 1 o-------------o atom 2        bond plantcell/pectin, k = 2.5, T_p = 1.2
//          |<-- r = 1.5 -->|             F(1) = +k (r - T_p) x_hat = +0.75 towards atom 2
//                                        U = 1/2 k (r - T_p)^2 = 0.1125

#include "atom.h"
#include "bond.h"
#include "error.h"
#include "exceptions.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "plantcell_utils.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

std::unique_ptr<LAMMPS> make_lammps()
{
  std::vector<const char *> args = {"lmp", "-log", "none", "-echo", "none", "-screen", "none"};
  return std::unique_ptr<LAMMPS>(
      new LAMMPS((int) args.size(), const_cast<char **>(args.data()), MPI_COMM_WORLD));
}

void two_atoms(LAMMPS *lmp, double r)
{
  const std::string cmds[] = {
      "units lj",
      "atom_style bond",
      "region box block -5 5 -5 5 -0.5 0.5",
      "create_box 1 box bond/types 1 extra/bond/per/atom 1",
      "create_atoms 1 single 0 0 0",
      "create_atoms 1 single " + std::to_string(r) + " 0 0",
      "mass 1 1.0",
      "bond_style plantcell/pectin",
      "bond_coeff 1 2.5 1.2",
      "create_bonds single/bond 1 1 2",
      "run 0 post no",
  };
  for (const auto &c : cmds) lmp->input->one(c);
}

}    // namespace

TEST(PlantCellPectin, HandComputedForceAndEnergy)
{
  auto lmp = make_lammps();
  two_atoms(lmp.get(), 1.5);
  Bond *bond = lmp->force->bond;
  ASSERT_NE(bond, nullptr);
  EXPECT_NEAR(bond->energy, 0.1125, 1e-14);
  double **f = lmp->atom->f;
  tagint *tag = lmp->atom->tag;
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    const double sign = (tag[i] == 1) ? 1.0 : -1.0;
    EXPECT_NEAR(f[i][0], sign * 0.75, 1e-14);
    EXPECT_NEAR(f[i][1], 0.0, 1e-15);
  }
  double fforce = 0.0;
  const double e = bond->single(1, 1.5 * 1.5, 0, 1, fforce);
  EXPECT_NEAR(e, 0.1125, 1e-14);
  EXPECT_NEAR(fforce * 1.5, -0.75, 1e-14);    // fforce * r = signed force along the bond
  EXPECT_DOUBLE_EQ(bond->equilibrium_distance(1), 1.2);
}

TEST(PlantCellPectin, ExtractGivesCoefficients)
{
  auto lmp = make_lammps();
  two_atoms(lmp.get(), 1.0);
  int dim = -1;
  auto *k = static_cast<double *>(lmp->force->bond->extract("k_pectin", dim));
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(dim, 1);
  EXPECT_DOUBLE_EQ(k[1], 2.5);
  auto *tp = static_cast<double *>(lmp->force->bond->extract("T_p", dim));
  ASSERT_NE(tp, nullptr);
  EXPECT_DOUBLE_EQ(tp[1], 1.2);
  EXPECT_EQ(lmp->force->bond->extract("nonsense", dim), nullptr);
}

TEST(PlantCellUtils, NumericParsesAndRejects)
{
  auto lmp = make_lammps();
  Error *error = lmp->error;
  EXPECT_DOUBLE_EQ(PlantCellUtils::numeric(FLERR, error, "Test", "x", "1e-3"), 1e-3);
  EXPECT_DOUBLE_EQ(PlantCellUtils::numeric(FLERR, error, "Test", "x", "-2.5"), -2.5);
  for (const char *bad : {"abc", "1.0x", "", "1e999", "nan", "inf"}) {
    try {
      PlantCellUtils::numeric(FLERR, error, "Test", "x", bad);
      ADD_FAILURE() << "no error for '" << bad << "'";
    } catch (LAMMPSException &e) {
      EXPECT_NE(std::string(e.what()).find("Test: x"), std::string::npos) << e.what();
    }
  }
  try {
    PlantCellUtils::require_positive(FLERR, error, "Test", "T_p", 0.0);
    ADD_FAILURE() << "no error for T_p = 0";
  } catch (LAMMPSException &e) {
    EXPECT_NE(std::string(e.what()).find("T_p must be > 0, got 0"), std::string::npos) << e.what();
  }
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  MPI_Finalize();
  return rc;
}
