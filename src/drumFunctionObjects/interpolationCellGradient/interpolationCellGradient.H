/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | rotatingGranularInterFoam
   \\    /   O peration     |
    \\  /    A nd           | An add-on to OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
    GPL-3.0-or-later.

    It is free software: you can redistribute it and/or modify it under the
    terms of the GNU General Public License as published by the Free Software
    Foundation, either version 3 of the License, or (at your option) any
    later version. It is distributed in the hope that it will be useful, but
    WITHOUT ANY WARRANTY; see <http://www.gnu.org/licenses/>.

Class
    Foam::interpolationCellGradient

Description
    Interpolation by the cell value plus the least-squares gradient times
    the offset from the cell centre:

        psi(x) = psi_c + (x - C_c) & (grad psi)_c

    for the point x in the cell c. It is exact for fields linear in space on
    any mesh. On a mesh extruded along an axis and sampled at the cell-centre
    plane, no boundary value of the end walls enters (cellPoint mixes them
    into the cells next to the wall through its point values).

    The gradient is computed once, when the interpolation is constructed.
    Registered for scalar and vector fields (a tensor has no gradient
    scheme).

Usage
    Selected by name, e.g. in the function object drumObservables:
    \verbatim
        interpolationScheme cellGradient;
    \endverbatim
    or in code:
    \verbatim
        autoPtr<interpolation<vector>> interp
        (
            interpolation<vector>::New("cellGradient", U)
        );
    \endverbatim

SourceFiles
    interpolationCellGradient.C
    makeInterpolationCellGradient.C

\*---------------------------------------------------------------------------*/

#ifndef interpolationCellGradient_H
#define interpolationCellGradient_H

#include "interpolation.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                  Class interpolationCellGradient Declaration
\*---------------------------------------------------------------------------*/

template<class Type>
class interpolationCellGradient
:
    public interpolation<Type>
{
    // Private Data

        //- The least-squares gradient of the field
        tmp
        <
            GeometricField
            <
                typename outerProduct<vector, Type>::type,
                fvPatchField,
                volMesh
            >
        > gradPsi_;


public:

    //- Runtime type information
    TypeName("cellGradient");


    // Constructors

        //- Construct from the field to interpolate
        interpolationCellGradient
        (
            const GeometricField<Type, fvPatchField, volMesh>& psi
        );


    // Member Functions

        //- Interpolate the field to the point in the cell celli (facei is
        //  not used)
        Type interpolate
        (
            const vector& position,
            const label celli,
            const label facei = -1
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "interpolationCellGradient.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
