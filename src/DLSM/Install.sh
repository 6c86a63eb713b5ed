# Install/unInstall package files in LAMMPS (make yes-dlsm / make no-dlsm)
# mode = 0/1/2 for uninstall/install/update

mode=$1

# enforce using portable C locale
LC_ALL=C
export LC_ALL

# arg1 = file, arg2 = file it depends on

action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    if (test -z "$2" || test -e ../$2) then
      cp $1 ..
      if (test $mode = 2) then
        echo "  updating src/$1"
      fi
    fi
  elif (test -n "$2") then
    if (test ! -e ../$2) then
      rm -f ../$1
    fi
  fi
}

# the package's files; the threaded variants only where the OPENMP package is installed

for file in *.cpp *.h; do
  test -f ${file} || continue
  case ${file} in
    *_omp.cpp|*_omp.h) action ${file} thr_omp.h ;;
    *) action ${file} ;;
  esac
done

# Eigen 3 (headers only): its include flags, from pkg-config where it knows Eigen, else
# Debian's place; edit PKG_SYSINC in src/Makefile.package for another

if (test $mode = 1) then
  if (test -e ../Makefile.package) then
    eigen=$(pkg-config --cflags eigen3 2>/dev/null || echo "-I/usr/include/eigen3")
    sed -i -e 's|-I[^ \t]*eigen3 ||g' ../Makefile.package
    sed -i -e "s|^PKG_SYSINC =[ \t]*|&${eigen} |" ../Makefile.package
  fi
elif (test $mode = 0) then
  if (test -e ../Makefile.package) then
    sed -i -e 's|-I[^ \t]*eigen3 ||g' ../Makefile.package
  fi
fi
